# Google Benchmark micro-benchmarks (Release flags, the same for every culler). Not tests: run
# them on purpose, e.g. build/tests/bench/vfc_cull_bench --benchmark_repetitions=5
find_package(benchmark CONFIG REQUIRED)

add_executable(vfc_cull_bench bv_test_bench.cpp)
target_link_libraries(vfc_cull_bench PRIVATE vfc_cull benchmark::benchmark_main)
