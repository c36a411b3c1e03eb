// Cost of one bounding-volume test for each culler: a flat hierarchy of 4096 volumes scattered
// around a frustum (about half outside), culled repeatedly; reported per volume. The temporal
// options have nothing to reuse here (every call is the same frame, so TR sees a static camera:
// see the walkthrough benchmark for those); this isolates the per-test cost.
#include "bench_support.h"

#include "vfc/cull/vfc_options.h"

namespace vfc::bench {
namespace {

struct FlatScene {
    CullHierarchy h;
    Frustum f;
};

const FlatScene& flatScene() {
    static const FlatScene scene = [] {
        Rng rng(42);
        HierarchyBuilder b;
        const int32_t root = b.addGroup(HierarchyBuilder::kNoParent);
        for (int i = 0; i < 4096; ++i) {
            const glm::vec3 c(rng.uniform(-60, 60), rng.uniform(-20, 20), rng.uniform(-110, 10));
            const glm::vec3 e(rng.uniform(0.2, 3), rng.uniform(0.2, 3), rng.uniform(0.2, 3));
            b.addLeafBox(root, Aabb{c - e, c + e}, 1);
        }
        FlatScene s;
        s.h = b.build();
        // Poison the root so every leaf is tested on its own.
        s.h.aabb[0] = Aabb{glm::vec3(NAN), glm::vec3(NAN)};
        s.h.obb[0].center = glm::vec3(NAN);
        s.h.sphere[0].radius = NAN;
        s.f = makeOrThrow(CameraPose{}, Projection::perspective(glm::radians(60.0), 16.0 / 9.0, 0.1, 100), s.h.coordinateBound);
        return s;
    }();
    return scene;
}

void perVolume(benchmark::State& state, const std::string& spec) {
    const FlatScene& s = flatScene();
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
        benchmark::RegisterBenchmark((std::string("BvTest/") + spec).c_str(), perVolume, std::string(spec));
    return 0;
}();

}  // namespace
}  // namespace vfc::bench
