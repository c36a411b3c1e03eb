# The interactive viewer: window loop, input mapping, key map, command scripts. A library so the
# vfcview binary and tests share it.
add_library(vfc_viewer STATIC
    debug_lines.cpp
    frame_log.cpp
    key_map.cpp
    line_renderer.cpp
    scene_load_job.cpp
    scene_viewport.cpp
    screenshot_writer.cpp
    viewer_app.cpp
    viewer_options.cpp
    viewer_script.cpp
    viewer_session.cpp
    viewer_session_commands.cpp
    window_input.cpp)
target_include_directories(vfc_viewer PUBLIC ${PROJECT_SOURCE_DIR}/src)
find_package(glfw3 3.3 CONFIG REQUIRED)
find_package(Threads REQUIRED)  # scene_load_job.cpp loads on a background thread
target_link_libraries(vfc_viewer PUBLIC vfc_ui vfc_headless vfc_occlusion vfc_gl vfc_camera vfc_cull vfc_app_common PRIVATE vfc_cli vfc_imgui glfw)
target_link_libraries(vfc_viewer PRIVATE Threads::Threads)
