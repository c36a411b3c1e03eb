# Headless capture: options, frame loop, result files, reference comparison. A library so tests
# can drive it with scenes of their own.
add_library(vfc_headless STATIC
    capture_report.cpp
    capture_run.cpp
    frame_watchdog.cpp
    frame_writer.cpp
    headless_capture.cpp
    headless_hud.cpp
    headless_options.cpp
    image_compare.cpp)
target_include_directories(vfc_headless PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vfc_headless PUBLIC vfc_gl vfc_cull vfc_occlusion vfc_camera vfc_app_common
                                   PRIVATE vfc_cli vfc_ui vfc_scene_loader nlohmann_json::nlohmann_json)
