# Google Benchmark micro-benchmarks (Release flags, the same for every culler). Not tests: run
# them on purpose, e.g. build/tests/bench/vfc_cull_bench --benchmark_repetitions=5
find_package(benchmark CONFIG REQUIRED)

add_executable(vfc_cull_bench bv_test_bench.cpp)
target_link_libraries(vfc_cull_bench PRIVATE vfc_cull benchmark::benchmark_main)

# The walkthrough benchmark needs the built-in scenes and the path generators.
if(NOT VFC_CORE_ONLY)
    add_executable(vfc_walkthrough_bench walkthrough_bench.cpp)
    target_link_libraries(vfc_walkthrough_bench PRIVATE vfc_cull vfc_builtin vfc_camera benchmark::benchmark_main)
endif()

# Built-in scene generation times.
add_executable(vfc_scene_bench scene_bench.cpp)
target_link_libraries(vfc_scene_bench PRIVATE vfc_builtin benchmark::benchmark_main)

# glTF load + both hierarchy builds for the ~180k-triangle shared models (reads ../shared at run
# time; a missing model is reported by the benchmark, not a build error).
if(TARGET vfc_gltf)
    add_executable(vfc_gltf_bench gltf_bench.cpp)
    target_link_libraries(vfc_gltf_bench PRIVATE vfc_gltf benchmark::benchmark_main)
    target_compile_definitions(vfc_gltf_bench PRIVATE VFC_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
endif()
