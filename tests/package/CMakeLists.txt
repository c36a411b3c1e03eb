# The culling core as an installed package, used by a project outside this tree. The installed
# libraries carry no sanitizer runtime for a consumer to link, so not in the sanitizer tree.
add_test(NAME package.consumer_builds_against_install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work)
vfc_test_properties(package.consumer_builds_against_install LABELS cli nosan TIMEOUT 300)
