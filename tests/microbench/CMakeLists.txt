# Google Benchmark micro-benchmarks (Release flags, the same for every culler): vfc_*_microbench,
# named apart from the `vfcview bench` subcommand (src/app/bench, tested in tests/app/bench). Not
# tests: run them on purpose, e.g. build/tests/microbench/vfc_cull_microbench --benchmark_repetitions=5
find_package(benchmark CONFIG REQUIRED)

# vfc_microbench(NAME source libraries...): vfc_NAME_microbench.
function(vfc_microbench name source)
    add_executable(vfc_${name}_microbench ${source})
    target_link_libraries(vfc_${name}_microbench PRIVATE ${ARGN} benchmark::benchmark_main)
endfunction()

# One bounding-volume test per culler (the GL-free core only).
vfc_microbench(cull bv_test_bench.cpp vfc_cull)
# The threaded culler's fork-join pool against oneTBB's parallel_for (docs/culling.md "Threads").
# TBB is a Debian package third_party/install-deps.sh installs; without it this one is skipped.
find_package(TBB CONFIG QUIET)
if(TBB_FOUND)
    vfc_microbench(pool pool_bench.cpp vfc_cull TBB::tbb)
    target_include_directories(vfc_pool_microbench PRIVATE ${PROJECT_SOURCE_DIR}/src)
else()
    message(STATUS "oneTBB not found: vfc_pool_microbench is not built (third_party/install-deps.sh installs libtbb-dev)")
endif()
# Run-time dispatch both ways: the project's function-attribute kernels against Google Highway's
# dynamic dispatch on the flat batch (docs/culling.md "Run-time dispatch"). Highway is a Debian
# package third_party/install-deps.sh installs; without it this one is skipped.
find_package(hwy CONFIG QUIET)
if(hwy_FOUND)
    vfc_microbench(dispatch dispatch_bench.cpp vfc_cull hwy::hwy)
    target_sources(vfc_dispatch_microbench PRIVATE flat_cull_hwy.cpp)
    target_include_directories(vfc_dispatch_microbench PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
    # As vfc_cull: no fused multiply-add in any target, so every kernel gives the scalar's bits.
    target_compile_options(vfc_dispatch_microbench PRIVATE -ffp-contract=off)
else()
    message(STATUS "Highway not found: vfc_dispatch_microbench is not built (third_party/install-deps.sh installs libhwy-dev)")
endif()
if(NOT VFC_CORE_ONLY)
    # A full cull per frame along a generated path: the built-in scenes and the path generators.
    vfc_microbench(walkthrough walkthrough_bench.cpp vfc_cull vfc_builtin vfc_camera)
    # Building the batched submission's command list of a frame (docs/drawing.md).
    vfc_microbench(command_list command_list_bench.cpp vfc_draw_core vfc_cull vfc_builtin)
    # Built-in scene generation times.
    vfc_microbench(scene scene_bench.cpp vfc_builtin)
    # glTF load + both hierarchy builds for the ~180k-triangle shared models (reads ../shared at
    # run time; a missing model is reported by the benchmark, not a build error).
    vfc_microbench(gltf gltf_bench.cpp vfc_gltf)
    target_compile_definitions(vfc_gltf_microbench PRIVATE VFC_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
endif()
