// The fork-join pool the threaded culler uses (the standard library's threads,
// src/cull/fork_join_pool.h) against oneTBB's parallel_for on the same loops: 16 tasks (the
// threaded culler's 8 pieces per thread on 2 cores) of a fixed amount of arithmetic each, from none
// to about 40 us. What a fork costs decides below which size the threaded culler walks on one
// thread (docs/culling.md "Threads"). Compare the pool and TBB at the same task length.
#include "cull/fork_join_pool.h"

#include <benchmark/benchmark.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include <array>
#include <cstdint>

namespace {

constexpr uint32_t kTasks = 16;

// One result per cache line, so the tasks do not share lines they write.
struct alignas(64) Slot {
    float value = 0;
};
std::array<Slot, kTasks> sink;

// `steps` dependent multiply-adds (about 1.3 ns each here): a task of fixed length that the
// optimizer cannot drop.
float spin(int64_t steps, float seed) {
    float x = seed;
    benchmark::DoNotOptimize(x);  // opaque: the same task every round must not be hoisted out
    for (int64_t k = 0; k < steps; ++k) x = x * 1.0000001f + 1e-7f;
    benchmark::DoNotOptimize(x);  // and the result used: the sink alone does not escape
    return x;
}

void BM_Serial(benchmark::State& state) {
    const int64_t steps = state.range(0);
    for (auto _ : state) {
        for (uint32_t i = 0; i < kTasks; ++i) sink[i].value = spin(steps, float(i));
        benchmark::ClobberMemory();
    }
}

void BM_ForkJoinPool(benchmark::State& state) {
    const int64_t steps = state.range(0);
    auto task = [&](uint32_t i) { sink[i].value = spin(steps, float(i)); };
    vfc::ForkJoinPool& pool = vfc::ForkJoinPool::shared();
    for (auto _ : state) {
        pool.forEach(kTasks, task);
        benchmark::ClobberMemory();
    }
    state.counters["threads"] = pool.threads();
}

void BM_TbbParallelFor(benchmark::State& state) {
    const int64_t steps = state.range(0);
    for (auto _ : state) {
        // One index per task, as the pool takes them (simple_partitioner: no grouping).
        tbb::parallel_for(
            uint32_t{0}, kTasks, [&](uint32_t i) { sink[i].value = spin(steps, float(i)); }, tbb::simple_partitioner{});
        benchmark::ClobberMemory();
    }
}

void taskLengths(benchmark::internal::Benchmark* b) {
    for (int64_t steps : {0, 300, 3000, 30000}) b->Arg(steps);
    b->UseRealTime()->Unit(benchmark::kMicrosecond);
}

BENCHMARK(BM_Serial)->Apply(taskLengths);
BENCHMARK(BM_ForkJoinPool)->Apply(taskLengths);
BENCHMARK(BM_TbbParallelFor)->Apply(taskLengths);

}  // namespace
