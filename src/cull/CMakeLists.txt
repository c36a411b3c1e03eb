# Culler interface, registry, the paper's culler, the baselines and statistics. No GL.
add_library(vfc_cull STATIC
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
    vfc_options.cpp)
target_include_directories(vfc_cull PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vfc_cull PUBLIC vfc_scene vfc_math)
