# Scene graph in flat arrays, culling hierarchy and its builder. No GL.
add_library(vfc_scene STATIC
    cull_hierarchy.cpp
    hierarchy_builder.cpp
    visible_set.cpp)
# Public headers (include/vfc/scene/), installed with the library; internal ones stay in src/.
target_sources(vfc_scene PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}/include FILES
          ${PROJECT_SOURCE_DIR}/include/vfc/scene/cull_hierarchy.h
          ${PROJECT_SOURCE_DIR}/include/vfc/scene/hierarchy_builder.h
          ${PROJECT_SOURCE_DIR}/include/vfc/scene/scene.h
          ${PROJECT_SOURCE_DIR}/include/vfc/scene/visible_set.h)
target_include_directories(vfc_scene PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_compile_features(vfc_scene PUBLIC cxx_std_20)
add_library(vfc::scene ALIAS vfc_scene)
set_target_properties(vfc_scene PROPERTIES EXPORT_NAME scene)
target_link_libraries(vfc_scene PUBLIC vfc_math)
