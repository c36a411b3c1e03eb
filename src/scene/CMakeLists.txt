# Scene graph in flat arrays, culling hierarchy, its builder and refit, the animation, the visible set. No GL.
vfc_core_library(scene
    SOURCES cull_hierarchy.cpp hierarchy_builder.cpp hierarchy_refit.cpp huge_pages.cpp scene_animation.cpp scene_motion.cpp visible_set.cpp
    PUBLIC_HEADERS cull_hierarchy.h hierarchy_builder.h hierarchy_refit.h scene.h scene_animation.h scene_motion.h visible_set.h
    DEPENDS vfc_math)
