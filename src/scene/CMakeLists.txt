# Scene graph in flat arrays, culling hierarchy and its builder. No GL.
add_library(vfc_scene STATIC
    cull_hierarchy.cpp
    hierarchy_builder.cpp
    visible_set.cpp)
target_include_directories(vfc_scene PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vfc_scene PUBLIC vfc_math)
