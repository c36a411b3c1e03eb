# The occlusion stage. GL-free: the depth pyramid, the conservative screen box, the hierarchical
# test (texel by texel where a whole box fails). With a context: every occluder is exact (pixel-identical to `none`, never culls a leaf the
# item-id oracle sees) behind every frustum culler, across resizes, hierarchy switches, cameras
# inside boxes, boxes through the near plane, and far from the origin, where depth is coarse.
vfc_gtest(SOURCES depth_pyramid_test.cpp hierarchy_occlusion_test.cpp screen_box_test.cpp texel_test_test.cpp
          LIBRARIES vfc_occlusion_core vfc_test_scene)
vfc_gtest(PART gl GL SOURCES occluder_test.cpp far_from_origin_test.cpp occlusion_rig.cpp
          LIBRARIES vfc_occlusion vfc_cull vfc_builtin vfc_gltf vfc_camera vfc_test_scene TIMEOUT 900)
# Imported glTF models from ../shared/models (label shared, registered only where it exists): the
# differing-pixel count of every frame of every occluder against `none`, printed; any difference
# fails.
if(TARGET vfc_image_compare AND EXISTS ${PROJECT_SOURCE_DIR}/../shared/models)
    vfc_cli_test(gltf_occluders LABELS gl nosan shared TIMEOUT 900
                 COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/gltf_occluders_test.sh $<TARGET_FILE:vfcview>
                         $<TARGET_FILE:vfc_image_compare> ${PROJECT_SOURCE_DIR}/../shared/models
                         ${CMAKE_CURRENT_BINARY_DIR}/gltf)
endif()
