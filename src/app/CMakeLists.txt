find_package(nlohmann_json 3 CONFIG REQUIRED)

# Configure-time facts for run summaries (a rebuild after a commit without reconfiguring keeps
# the old revision; the summary is a record of the build, not of the checkout).
execute_process(COMMAND git rev-parse HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE VFC_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_rc)
if(NOT git_rc EQUAL 0 OR VFC_GIT_REVISION STREQUAL "")
    set(VFC_GIT_REVISION "unknown")
endif()

# What every command that writes result files shares: atomic writing and CSV row formatting.
add_library(vfc_atomic_file STATIC atomic_file.cpp csv_rows.cpp resolution.cpp)
target_include_directories(vfc_atomic_file PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vfc_atomic_file PUBLIC vfc_cull vfc_math)

# One command-line parser (CLI11) for every command.
add_subdirectory(cli)

add_subdirectory(bench)

# Headless capture: options, frame loop, result files. A library so tests can drive it with
# scenes of their own.
add_library(vfc_headless STATIC
    capture_report.cpp
    capture_run.cpp
    frame_watchdog.cpp
    frame_writer.cpp
    headless_capture.cpp
    headless_hud.cpp
    headless_options.cpp
    image_compare.cpp
    output_template.cpp
    scene_source.cpp)
target_include_directories(vfc_headless PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vfc_headless PUBLIC vfc_gl vfc_cull vfc_camera vfc_atomic_file PRIVATE vfc_cli vfc_ui nlohmann_json::nlohmann_json)
target_compile_definitions(vfc_headless PRIVATE
    VFC_VERSION="${PROJECT_VERSION}" VFC_BUILD_TYPE="${CMAKE_BUILD_TYPE}" VFC_GIT_REVISION="${VFC_GIT_REVISION}")
target_link_libraries(vfc_headless PRIVATE vfc_scene_loader)

# The export subcommands (export-bounds, export-gltf). No GL: a library so tests call them.
add_library(vfc_export STATIC
    bounds_export.cpp
    cmd_export_bounds.cpp
    cmd_export_gltf.cpp
    export_command.cpp
    glb_export.cpp
    json_writer.cpp)
target_include_directories(vfc_export PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vfc_export PUBLIC vfc_scene vfc_atomic_file vfc_cli PRIVATE vfc_builtin vfc_scene_loader)

# The command line of gen-path, apart from the command so tests can parse without running it.
add_library(vfc_gen_path_options STATIC gen_path_options.cpp)
target_include_directories(vfc_gen_path_options PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vfc_gen_path_options PUBLIC vfc_cli vfc_camera)

add_executable(vfcview
    main.cpp
    cli.cpp
    cmd_gen_path.cpp
    subcommands.cpp)
# The binary sits at the top of the build tree: build/vfcview.
set_target_properties(vfcview PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(vfcview PRIVATE vfc_cli vfc_headless vfc_cull vfc_export vfc_camera vfc_bench_cmd
                                      vfc_gen_path_options vfc_builtin)
# The interactive viewer (src/app/viewer, ImGui panels in src/ui).
add_subdirectory(viewer)
target_link_libraries(vfcview PRIVATE vfc_viewer)
target_compile_definitions(vfcview PRIVATE VFC_VERSION="${PROJECT_VERSION}" VFC_GIT_REVISION="${VFC_GIT_REVISION}")
