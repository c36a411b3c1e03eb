# ImGui panels: read a UiModel, emit ViewerCommands. No GL calls (the backend lives in
# third_party/imgui and is driven by the viewer).
add_library(vfc_ui STATIC
    camera_panel.cpp
    compare_panel.cpp
    culling_panel.cpp
    flow_layout.cpp
    frame_stages.cpp
    help_overlay.cpp
    history_plot.cpp
    layout_recorder.cpp
    load_notice.cpp
    plot_scale.cpp
    scene_panel.cpp
    sidebar.cpp
    stats_history.cpp
    stats_overlay.cpp
    stats_panel.cpp
    ui_layout.cpp)
target_include_directories(vfc_ui PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vfc_ui PUBLIC vfc_cull vfc_camera vfc_scene vfc_imgui)
