# The occlusion stage. GL-free: the depth pyramid, the conservative screen box, the hierarchical
# test. With a context: every occluder is exact (pixel-identical to `none`, never culls a leaf the
# item-id oracle sees) behind every frustum culler, across resizes, hierarchy switches, cameras
# inside boxes and boxes through the near plane.
vfc_gtest(SOURCES depth_pyramid_test.cpp hierarchy_occlusion_test.cpp screen_box_test.cpp
          LIBRARIES vfc_occlusion_core vfc_test_scene)
vfc_gtest(PART gl GL SOURCES occluder_test.cpp
          LIBRARIES vfc_occlusion vfc_cull vfc_builtin vfc_camera vfc_test_scene TIMEOUT 900)
