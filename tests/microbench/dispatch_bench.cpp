// Run-time dispatch measured both ways (docs/culling.md "Run-time dispatch"): the flat batch cull
// over N boxes through the project's kernels (scalar, SSE2, and AVX2 compiled under a function
// target attribute, cull/wide_kernels_avx2.cpp, chosen at run time) and through Google Highway's
// dynamic dispatch (flat_cull_hwy.cpp, the best target this CPU runs). The same boxes, planes,
// flags and arithmetic; each variant's bits are checked against the scalar twin's before it is
// timed. Reported per box. Built when Debian's libhwy-dev is installed.
#include "bench_support.h"
#include "flat_cull_hwy.h"

#include "cull/wide_planes.h"
#include "vfc/cull/simd_level.h"

#include <map>
#include <vector>

namespace vfc::bench {
namespace {

struct Batch {
    FlatBoxes boxes;
    WidePlanes planes;
};

// `count` boxes scattered around a frustum, about half outside it (as bv_test_bench.cpp's).
const Batch& batch(uint32_t count) {
    static std::map<uint32_t, Batch> made;  // node-based: a reference stays valid as it grows
    if (const auto it = made.find(count); it != made.end()) return it->second;
    Batch b;
    Rng rng(42);
    b.boxes.count = count;
    b.boxes.paddedCount = (count + 63) / 64 * 64;
    for (auto& axis : b.boxes.bound) axis.assign(b.boxes.paddedCount, 0.0f);
    for (uint32_t i = 0; i < count; ++i) {
        const glm::vec3 c(rng.uniform(-60, 60), rng.uniform(-20, 20), rng.uniform(-110, 10));
        const glm::vec3 e(rng.uniform(0.2, 3), rng.uniform(0.2, 3), rng.uniform(0.2, 3));
        for (int a = 0; a < 3; ++a) b.boxes.bound[a][i] = c[a] - e[a], b.boxes.bound[3 + a][i] = c[a] + e[a];
    }
    b.planes = makeWidePlanes(
        makeOrThrow(CameraPose{}, Projection::perspective(glm::radians(60.0), 16.0 / 9.0, 0.1, 100), 200.0f));
    return made.emplace(count, std::move(b)).first->second;
}

using Kernel = void (*)(const FlatBoxes&, const WidePlanes&, uint64_t*);

void perBox(benchmark::State& state, Kernel kernel, bool needsAvx2) {
    if (needsAvx2 && detectedSimdLevel() < SimdLevel::Avx2) {
        state.SkipWithError("this CPU has no AVX2");
        return;
    }
    const Batch& b = batch(static_cast<uint32_t>(state.range(0)));
    std::vector<uint64_t> visible(b.boxes.paddedCount / 64), expected(visible.size());
    flatCullScalar(b.boxes, b.planes, expected.data());
    kernel(b.boxes, b.planes, visible.data());
    if (visible != expected) {
        state.SkipWithError("the kernel's bits differ from the scalar twin's");
        return;
    }
    for (auto _ : state) {
        kernel(b.boxes, b.planes, visible.data());
        benchmark::DoNotOptimize(visible.data());
        benchmark::ClobberMemory();
    }
    state.counters["ns_per_box"] = benchmark::Counter(static_cast<double>(b.boxes.count),
                                                      benchmark::Counter::kIsIterationInvariantRate |
                                                          benchmark::Counter::kInvert);
}

void highwayAvx2(const FlatBoxes& boxes, const WidePlanes& planes, uint64_t* visible) {
    // Where the build has no AVX2 target (off x86) the result stays all-visible, which the check
    // against the scalar twin refuses: never a silent scalar measurement under this name.
    if (!flatCullHighwayAvx2(boxes, planes, visible))
        for (size_t w = 0; w < boxes.paddedCount / 64; ++w) visible[w] = ~uint64_t{0};
}

// Grouped by size; run with --benchmark_repetitions=N --benchmark_enable_random_interleaving=true
// to interleave the variants (docs/benchmarks.md).
const int kRegistered = [] {
    const std::string highway = "Flat/highway-dispatch-" + highwayTargetName();
    for (const int64_t n : {4096, 65536, 819200}) {
        benchmark::RegisterBenchmark("Flat/scalar", perBox, &flatCullScalar, false)->Arg(n);
        benchmark::RegisterBenchmark("Flat/sse2", perBox, &flatCullSse2, false)->Arg(n);
        benchmark::RegisterBenchmark("Flat/avx2-attribute", perBox, &flatCullAvx2, true)->Arg(n);
        benchmark::RegisterBenchmark(highway.c_str(), perBox, &flatCullHighway, false)->Arg(n);
        benchmark::RegisterBenchmark("Flat/highway-AVX2", perBox, &highwayAvx2, true)->Arg(n);
    }
    return 0;
}();

}  // namespace
}  // namespace vfc::bench
