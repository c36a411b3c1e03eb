// Generation time of each built-in scene (issue 3: "generated in well under a second"; the city
// target is < 2 s). Run: build/tests/microbench/vfc_scene_microbench
#include "scene/builtin_scenes.h"

#include <benchmark/benchmark.h>

namespace {

void generate(benchmark::State& state, const char* name) {
    uint64_t nodes = 0, triangles = 0;
    for (auto _ : state) {
        vfc::Scene s;
        vfc::makeBuiltinScene(name, vfc::kDefaultSceneSeed, s);
        nodes = s.authored.bvh.nodeCount();
        triangles = s.triangleCount;
        benchmark::DoNotOptimize(s.vertices.data());
    }
    state.counters["nodes"] = static_cast<double>(nodes);
    state.counters["triangles"] = static_cast<double>(triangles);
}

BENCHMARK_CAPTURE(generate, factory, "factory")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(generate, cell, "cell")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(generate, shopfloor, "shopfloor")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(generate, city, "city")->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
