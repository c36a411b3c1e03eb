# The built-in scenes and the export subcommands.
find_package(nlohmann_json 3 CONFIG REQUIRED)
add_executable(vfc_builtin_tests
    builtin_scenes_test.cpp
    export_test.cpp)
target_link_libraries(vfc_builtin_tests PRIVATE vfc_builtin vfc_export vfc_tinygltf nlohmann_json::nlohmann_json
                                                GTest::gtest_main)
gtest_discover_tests(vfc_builtin_tests DISCOVERY_TIMEOUT 60)

# The million-node city: ~2 s in Release, ~40 s under ASan, where it runs only with -L soak.
add_executable(vfc_builtin_city_tests city_scene_test.cpp)
target_link_libraries(vfc_builtin_city_tests PRIVATE vfc_builtin GTest::gtest_main)
if(VFC_SANITIZE)
    gtest_discover_tests(vfc_builtin_city_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS soak)
else()
    gtest_discover_tests(vfc_builtin_city_tests DISCOVERY_TIMEOUT 60)
endif()
