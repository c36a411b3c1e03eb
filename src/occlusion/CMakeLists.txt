# The occlusion stage (docs/occlusion.md). vfc_occlusion_core is GL-free (the depth pyramid, the
# conservative screen box, the hierarchical test) and tested without a context; vfc_occlusion holds
# the occluders, which draw, and their registry.
add_library(vfc_occlusion_core STATIC box_depth_bound.cpp depth_pyramid.cpp hierarchy_occlusion.cpp occluder_selection.cpp
            pixel_owners.cpp screen_box.cpp)
target_include_directories(vfc_occlusion_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vfc_occlusion_core PUBLIC vfc_scene vfc_math)

add_library(vfc_occlusion STATIC chc_occluder.cpp frame_depth_seed.cpp hiz_occluder.cpp occluder.cpp occluder_registry.cpp)
target_link_libraries(vfc_occlusion PUBLIC vfc_occlusion_core vfc_gl)
