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
# Public headers (include/vfc/cull/), installed with the library; internal ones stay in src/.
target_sources(vfc_cull PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}/include FILES
          ${PROJECT_SOURCE_DIR}/include/vfc/cull/cull_stats.h
          ${PROJECT_SOURCE_DIR}/include/vfc/cull/culler.h
          ${PROJECT_SOURCE_DIR}/include/vfc/cull/registry.h
          ${PROJECT_SOURCE_DIR}/include/vfc/cull/vfc_options.h)
target_include_directories(vfc_cull PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_compile_features(vfc_cull PUBLIC cxx_std_20)
add_library(vfc::cull ALIAS vfc_cull)
set_target_properties(vfc_cull PROPERTIES EXPORT_NAME cull)
target_link_libraries(vfc_cull PUBLIC vfc_scene vfc_math)
