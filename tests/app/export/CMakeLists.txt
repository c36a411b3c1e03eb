# export-bounds and export-gltf: JSON and GLB written from built-in scenes, bad input refused.
find_package(nlohmann_json 3 CONFIG REQUIRED)
vfc_gtest(SOURCES export_test.cpp
          LIBRARIES vfc_export vfc_builtin vfc_tinygltf nlohmann_json::nlohmann_json)

# Khronos' glTF-Validator (installed by third_party/install-deps.sh into build-tools/, run with
# Node.js) over export-gltf's output: the built-in scenes, and re-exports of the shared models
# where ../shared is beside the project (label shared). Any error or warning fails.
find_program(VFC_NODE node)
if(NOT VFC_NODE)
    set(VFC_NODE node)  # the test then fails naming what is missing
endif()
set(validator_dir ${PROJECT_SOURCE_DIR}/build-tools/gltf-validator)
vfc_cli_test(gltf_validator_builtin TIMEOUT 600
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/gltf_validator_test.sh $<TARGET_FILE:vfcview> ${VFC_NODE}
                     ${validator_dir} ${CMAKE_CURRENT_BINARY_DIR}/validator-builtin builtin)
if(EXISTS ${PROJECT_SOURCE_DIR}/../shared/models)
    vfc_cli_test(gltf_validator_shared LABELS shared TIMEOUT 600
                 COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/gltf_validator_test.sh $<TARGET_FILE:vfcview> ${VFC_NODE}
                         ${validator_dir} ${CMAKE_CURRENT_BINARY_DIR}/validator-shared
                         ${PROJECT_SOURCE_DIR}/../shared/models)
endif()
