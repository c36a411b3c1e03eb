# Scene graph in flat arrays, culling hierarchy and its builder, the visible set. No GL.
vfc_core_library(scene
    SOURCES cull_hierarchy.cpp hierarchy_builder.cpp visible_set.cpp
    PUBLIC_HEADERS cull_hierarchy.h hierarchy_builder.h scene.h visible_set.h
    DEPENDS vfc_math)
