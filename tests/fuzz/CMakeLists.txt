# libFuzzer targets (docs/testing.md "Fuzzing"), built only in the fuzz tree (-DVFC_FUZZ=ON,
# clang, AddressSanitizer + UBSan: the `fuzz` preset). Each runs for VFC_FUZZ_SECONDS in the
# default test command (label fuzz) over seeds the project writes itself (vfc_fuzz_seeds) and,
# where ../shared is there, the shared models and malformed corpus. Inputs a run found and that
# were fixed are kept in regressions/<target>/ and run as their own test.
set(VFC_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz target runs in the test suite")

add_executable(vfc_fuzz_seeds fuzz_seeds.cpp ${VFC_TESTS_DIR}/scene/gltf/handmade_model.cpp
               ${VFC_TESTS_DIR}/scene/gltf/generated_corpus.cpp)
target_include_directories(vfc_fuzz_seeds PRIVATE ${VFC_TESTS_DIR})
target_link_libraries(vfc_fuzz_seeds PRIVATE vfc_cull)
set(seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)
add_test(NAME fuzz.seeds COMMAND vfc_fuzz_seeds ${seeds} ${PROJECT_SOURCE_DIR}/scenes/paths ${VFC_TESTS_DIR}/app/viewer)
vfc_test_properties(fuzz.seeds LABELS fuzz)
set_tests_properties(fuzz.seeds PROPERTIES FIXTURES_SETUP fuzz_seeds)

add_custom_target(vfc_fuzz_targets)
add_dependencies(vfc_fuzz_targets vfc_fuzz_seeds)
# vfc_fuzz_target(NAME SOURCE [SOURCES more...] LIBRARIES... [DICT file] [SEEDS dirs...]): vfc_NAME_fuzz and the
# tests fuzz.NAME (a bounded run) and fuzz.NAME_regressions (where regressions/NAME has files).
function(vfc_fuzz_target name source)
    cmake_parse_arguments(PARSE_ARGV 2 arg "" "DICT" "SOURCES;LIBRARIES;SEEDS")
    set(target vfc_${name}_fuzz)
    add_executable(${target} ${source} ${arg_SOURCES})
    target_link_libraries(${target} PRIVATE ${arg_LIBRARIES})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
    add_dependencies(vfc_fuzz_targets ${target})
    if(NOT arg_DICT)
        set(arg_DICT -)
    endif()
    add_test(NAME fuzz.${name}
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${target}> ${VFC_FUZZ_SECONDS}
                     ${CMAKE_CURRENT_BINARY_DIR}/runs/${name} ${arg_DICT} ${seeds}/${name} ${arg_SEEDS})
    vfc_test_properties(fuzz.${name} LABELS fuzz TIMEOUT 600)
    set_tests_properties(fuzz.${name} PROPERTIES FIXTURES_REQUIRED fuzz_seeds)
    file(GLOB found ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
    if(found)
        add_test(NAME fuzz.${name}_regressions COMMAND ${target} ${found})
        vfc_test_properties(fuzz.${name}_regressions LABELS fuzz)
    endif()
endfunction()

set(shared ${PROJECT_SOURCE_DIR}/../shared)
vfc_fuzz_target(gltf gltf_fuzz.cpp LIBRARIES vfc_gltf DICT ${CMAKE_CURRENT_SOURCE_DIR}/gltf.dict
                SEEDS ${shared}/gltf-invalid/json ${shared}/gltf-invalid/glb ${shared}/gltf-invalid/node
                      ${shared}/gltf-invalid/mesh ${shared}/gltf-invalid/accessor ${shared}/models/Box
                      ${shared}/models/SimpleSparseAccessor ${PROJECT_SOURCE_DIR}/scenes/small)
vfc_fuzz_target(camera_path camera_path_fuzz.cpp LIBRARIES vfc_camera)
vfc_fuzz_target(culler_spec culler_spec_fuzz.cpp LIBRARIES vfc_cull)
vfc_fuzz_target(command_line command_line_fuzz.cpp LIBRARIES vfc_cli vfc_scene vfc_draw_core)
# The script parser is part of the viewer; its two files are compiled in rather than the whole
# viewer library (the GL occluders come only for their spec check, the camera library for the
# whole-file reader a script is read with, the command-line library for the name checks).
vfc_fuzz_target(viewer_script viewer_script_fuzz.cpp
                SOURCES ${PROJECT_SOURCE_DIR}/src/app/viewer/viewer_script.cpp ${PROJECT_SOURCE_DIR}/src/app/viewer/key_map.cpp
                LIBRARIES vfc_cli vfc_occlusion vfc_app_common vfc_draw_core vfc_cull vfc_camera)
