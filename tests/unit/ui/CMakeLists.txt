# The viewer's GL-free UI logic: plot scales, statistics windows, frame stages, the layout dump
# and the scene viewport.
add_executable(vfc_ui_tests
    frame_stages_test.cpp
    plot_scale_test.cpp
    scene_viewport_test.cpp
    stats_history_test.cpp
    ui_layout_test.cpp)
target_link_libraries(vfc_ui_tests PRIVATE vfc_ui vfc_viewer GTest::gtest_main)
gtest_discover_tests(vfc_ui_tests DISCOVERY_TIMEOUT 60)
