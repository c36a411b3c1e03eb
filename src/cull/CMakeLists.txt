# Culler interface, registry, the paper's culler, the baselines and statistics. No GL.
find_package(Threads REQUIRED)  # simd-aabb-mt's worker threads
vfc_core_library(cull
    SOURCES
        clip_aabb_culler.cpp
        dop_kinds.cpp
        culler.cpp
        flat_aabb_culler.cpp
        flat_boxes.cpp
        fork_join_pool.cpp
        frontier_aabb_culler.cpp
        none_culler.cpp
        parallel_simd_culler.cpp
        registry.cpp
        simd_aabb_culler.cpp
        simd_level.cpp
        simple_sphere_culler.cpp
        sphere_baseline_cullers.cpp
        temporal_coherence.cpp
        sweep_schedule.cpp
        translation_sweep.cpp
        traversal.cpp
        vfc_culler_aabb.cpp
        vfc_culler_dop14.cpp
        vfc_culler_dop18.cpp
        vfc_culler_obb.cpp
        vfc_culler_sphere.cpp
        vfc_frame.cpp
        vfc_options.cpp
        wide_aabb_culler.cpp
        wide_kernels_avx2.cpp
        wide_kernels_sse2.cpp
        wide_tree.cpp
    PUBLIC_HEADERS cull_stats.h culler.h registry.h simd_level.h vfc_options.h
    DEPENDS vfc_scene vfc_math Threads::Threads)
# The SIMD kernels and their scalar twins must round alike: no fused multiply-add, whatever
# -march a consumer builds with (docs/culling.md "Wide hierarchies and the flat batch").
target_compile_options(vfc_cull PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
# The paper's culler is instantiated for every combination of its options (2^8-2^9 functions per
# volume kind). Under the sanitizers at -O2 -g each of those files takes about four minutes; at -O1
# with line tables only, a third of that, and the reports still name file and line.
if(VFC_SANITIZE OR VFC_FUZZ)
    set_source_files_properties(vfc_culler_aabb.cpp vfc_culler_obb.cpp vfc_culler_sphere.cpp vfc_culler_dop14.cpp
                                vfc_culler_dop18.cpp PROPERTIES COMPILE_OPTIONS "-O1;-g1")
endif()
