# Culler interface, registry, the paper's culler, the baselines and statistics. No GL.
vfc_core_library(cull
    SOURCES
        clip_aabb_culler.cpp
        culler.cpp
        none_culler.cpp
        registry.cpp
        simd_aabb_culler.cpp
        simple_sphere_culler.cpp
        sphere_baseline_cullers.cpp
        temporal_coherence.cpp
        traversal.cpp
        vfc_culler_instances.cpp
        vfc_frame.cpp
        vfc_options.cpp
    PUBLIC_HEADERS cull_stats.h culler.h registry.h vfc_options.h
    DEPENDS vfc_scene vfc_math)
