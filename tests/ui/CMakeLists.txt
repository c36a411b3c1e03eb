# The viewer's GL-free UI logic: plot scales, statistics windows, frame stages, the layout dump
# and the scene viewport.
vfc_gtest(SOURCES frame_stages_test.cpp plot_scale_test.cpp scene_viewport_test.cpp stats_history_test.cpp
                  ui_layout_test.cpp
          LIBRARIES vfc_ui vfc_viewer)
