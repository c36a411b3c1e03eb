// Cost of one bounding-volume test for each culler: a flat hierarchy of 4096 volumes scattered
// around a frustum (about half outside), culled repeatedly; reported per volume. Two orders:
// "random" (neighbours unrelated, so every early-out branch is a coin toss: the worst case for
// the branchy plane loops) and "coherent" (sorted along x, as neighbouring nodes of a real
// hierarchy are, so verdicts come in runs and branches predict). The temporal
// options have nothing to reuse here (every call is the same frame, so TR sees a static camera:
// see the walkthrough benchmark for those); this isolates the per-test cost.
#include "bench_support.h"

#include "cull/vfc_options.h"

#include <algorithm>
#include <vector>

namespace vfc::bench {
namespace {

struct FlatScene {
    CullHierarchy h;
    Frustum f;
};

FlatScene makeFlatScene(bool coherent) {
        Rng rng(42);
        std::vector<Aabb> boxes;
        for (int i = 0; i < 4096; ++i) {
            const glm::vec3 c(rng.uniform(-60, 60), rng.uniform(-20, 20), rng.uniform(-110, 10));
            const glm::vec3 e(rng.uniform(0.2, 3), rng.uniform(0.2, 3), rng.uniform(0.2, 3));
            boxes.push_back(Aabb{c - e, c + e});
        }
        if (coherent)
            std::sort(boxes.begin(), boxes.end(), [](const Aabb& a, const Aabb& b) { return a.min.x < b.min.x; });
        HierarchyBuilder b;
        const int32_t root = b.addGroup(HierarchyBuilder::kNoParent);
        for (const Aabb& box : boxes) b.addLeafBox(root, box, 1);
        FlatScene s;
        s.h = b.build();
        // Poison the root so every leaf is tested on its own.
        s.h.aabb[0] = Aabb{glm::vec3(NAN), glm::vec3(NAN)};
        s.h.obb[0].center = glm::vec3(NAN);
        s.h.sphere[0].radius = NAN;
        s.f = makeOrThrow(CameraPose{}, Projection::perspective(glm::radians(60.0), 16.0 / 9.0, 0.1, 100), s.h.coordinateBound);
        return s;
}

const FlatScene& flatScene(bool coherent) {
    static const FlatScene random = makeFlatScene(false), sorted = makeFlatScene(true);
    return coherent ? sorted : random;
}

void perVolume(benchmark::State& state, const std::string& spec, bool coherent) {
    const FlatScene& s = flatScene(coherent);
    auto culler = createOrThrow(spec);
    culler->bind(s.h);
    VisibleSet visible;
    for (auto _ : state) {
        culler->cull(s.f, visible, nullptr);
        benchmark::DoNotOptimize(visible.ranges().data());
    }
    state.SetItemsProcessed(state.iterations() * int64_t(s.h.nodeCount()));
    state.counters["ns_per_test"] = benchmark::Counter(double(s.h.nodeCount()), benchmark::Counter::kIsIterationInvariantRate |
                                                                                    benchmark::Counter::kInvert);
}

const int kRegistered = [] {
    for (const char* spec : {"clip-aabb", "vfc-aabb", "vfc-aabb:np", "vfc-aabb:oct,np", "simd-aabb", "vfc-obb", "vfc-sphere",
                             "exact-sphere", "plane-sphere", "simple-sphere", "simple-sphere-octant",
                             "simple-sphere-nonsym"})
        for (bool coherent : {false, true})
            benchmark::RegisterBenchmark((std::string("BvTest/") + (coherent ? "coherent/" : "random/") + spec).c_str(),
                                         perVolume, std::string(spec), coherent);
    return 0;
}();

}  // namespace
}  // namespace vfc::bench
