// A full hierarchical cull per frame of a built-in scene along a generated camera path:
// microseconds per frame for each culler. The paper's Tables 1-9 come from `vfcview bench`, which
// interleaves variants and reports medians and spread; this is the Google Benchmark view of the
// same work for quick comparisons.
#include "bench_support.h"

#include "cull/baseline_cullers.h"
#include "cull/translation_sweep.h"

#include "camera/path_generator.h"
#include "scene/builtin_scenes.h"

#include <map>
#include <tuple>

namespace vfc::bench {
namespace {

struct Walkthrough {
    Scene scene;
    std::vector<Frustum> frames;
};

// The micro-benchmark's own paths: 300 frames, far plane at 1 km. `asBench`: the path and
// projection of `vfcview bench`'s default run instead (600 frames, far plane at twice the
// scene's diagonal), for comparisons with its tables.
const Walkthrough& walkthrough(const std::string& sceneName, NavigationKind kind, bool asBench = false) {
    static std::map<std::tuple<std::string, int, bool>, Walkthrough> cache;
    auto key = std::tuple{sceneName, int(kind), asBench};
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    Walkthrough w;
    if (!makeBuiltinScene(sceneName, kDefaultSceneSeed, w.scene)) throw std::runtime_error("no scene " + sceneName);
    const CullHierarchy& h = w.scene.authored.bvh;
    PathRequest req;
    req.sceneMin = glm::dvec3(h.aabb[0].min);
    req.sceneMax = glm::dvec3(h.aabb[0].max);
    req.frames = asBench ? 600 : 300;
    req.seed = 1;
    if (!w.scene.viewpoints.empty()) req.start = w.scene.viewpoints[0].pose;
    const CameraPath path = generatePath(kind, req);
    const double diagonal = glm::length(req.sceneMax - req.sceneMin);
    const Projection proj = Projection::perspective(glm::radians(60.0), 16.0 / 9.0, 0.1,
                                                    asBench ? std::max(100.0, 2.0 * diagonal) : 1000.0);
    for (const Keyframe& k : path.keys) w.frames.push_back(makeOrThrow(k.pose, proj, h.coordinateBound));
    return cache.emplace(key, std::move(w)).first->second;
}

// The temporal frontier without its fallback to walking (how its cut alone performs).
const std::string kFrontierKeepingItsCut = "frontier-aabb(always-keeps-cut)";
// The temporal frontier with its translation sweep built at once (what the sweep alone costs).
const std::string kFrontierSweepingAtOnce = "frontier-aabb(sweeps-at-once)";

void cullPath(benchmark::State& state, const std::string& sceneName, NavigationKind kind, const std::string& spec,
              bool asBench) {
    const Walkthrough& w = walkthrough(sceneName, kind, asBench);
    auto culler = spec == kFrontierKeepingItsCut    ? makeFrontierAabbCuller(FrontierPolicy::AlwaysKeepCut)
                  : spec == kFrontierSweepingAtOnce ? makeFrontierAabbCuller(FrontierPolicy::SweepsAtOnce)
                                                    : createOrThrow(spec);
    culler->bind(w.scene.authored.bvh);
    VisibleSet visible;
    uint64_t ranges = 0, frames = 0;
    for (auto _ : state) {
        // Each pass starts from cold temporal caches, as each of `vfcview bench`'s rounds does:
        // otherwise a temporal culler's caches (the frontier's translation sweep) would be built
        // once and serve every later pass, the jump back to the path's start included.
        culler->invalidate();
        for (const Frustum& f : w.frames) {
            culler->cull(f, visible, nullptr);
            benchmark::DoNotOptimize(visible.ranges().data());
            ranges += visible.ranges().size();
        }
        frames += w.frames.size();
    }
    state.counters["ranges"] = double(ranges) / double(std::max<uint64_t>(frames, 1));
    state.counters["us_per_frame"] = benchmark::Counter(double(w.frames.size()) * 1e-6,
                                                        benchmark::Counter::kIsIterationInvariantRate |
                                                            benchmark::Counter::kInvert);
    state.counters["nodes"] = double(w.scene.authored.bvh.nodeCount());
}

// What building frontier-aabb's translation sweep costs (its schedule weighs this against
// walking), and a walk's node visit for the same scene: ns per leaf and per visit.
void buildSweep(benchmark::State& state, const std::string& sceneName) {
    const Walkthrough& w = walkthrough(sceneName, NavigationKind::Translation);
    TranslationSweep sweep;
    for (auto _ : state) {
        sweep.build(w.scene.authored.bvh, w.frames.front());
        benchmark::DoNotOptimize(sweep.visibleRanges().data());
    }
    state.counters["ns_per_leaf"] = benchmark::Counter(double(w.scene.authored.bvh.leafCount()) * 1e-9,
                                                       benchmark::Counter::kIsIterationInvariantRate |
                                                           benchmark::Counter::kInvert);
}

const int kRegistered = [] {
    const char* specs[] = {"none", "clip-aabb", "vfc-aabb", "vfc-aabb:np", "vfc-aabb:pc,np", "vfc-aabb:pc,oct,np",
                           "vfc-aabb:pc,tr,np", "vfc-aabb:pc,mask,np", "vfc-aabb:all", "simd-aabb", "vfc-obb:pc",
                           "exact-sphere", "vfc-sphere:pc", "simple-sphere", "simple-sphere-nonsym",
                           "wide4-aabb", "wide8-aabb", "flat-aabb", "frontier-aabb",
                           kFrontierKeepingItsCut.c_str(), kFrontierSweepingAtOnce.c_str()};
    for (const char* scene : {"factory", "cell", "shopfloor"})
        for (NavigationKind kind : {NavigationKind::General, NavigationKind::Translation, NavigationKind::Rotation})
            for (const char* spec : specs)
                benchmark::RegisterBenchmark(("Walkthrough/" + std::string(scene) + "/" +
                                              std::string(navigationKindName(kind)) + "/" + spec).c_str(),
                                             cullPath, std::string(scene), kind, std::string(spec), false);
    // The million-node city, for the cullers meant for large scenes.
    for (NavigationKind kind : {NavigationKind::General, NavigationKind::Translation})
        for (const char* spec : {"simd-aabb", "simd-aabb-mt", "wide8-aabb", "flat-aabb", "frontier-aabb"})
            benchmark::RegisterBenchmark(
                ("Walkthrough/city/" + std::string(navigationKindName(kind)) + "/" + spec).c_str(), cullPath,
                std::string("city"), kind, std::string(spec), false);
    // vfcview bench's own paths (its tables' culls, without its interleaving).
    for (const char* scene : {"factory", "cell", "shopfloor"})
        for (NavigationKind kind : {NavigationKind::Translation, NavigationKind::Rotation})
            for (const char* spec : {"clip-aabb", "simd-aabb", "frontier-aabb", kFrontierSweepingAtOnce.c_str()})
                benchmark::RegisterBenchmark(("BenchPath/" + std::string(scene) + "/" + std::string(navigationKindName(kind)) +
                                              "/" + spec).c_str(),
                                             cullPath, std::string(scene), kind, std::string(spec), true);
    for (const char* scene : {"factory", "city"})
        benchmark::RegisterBenchmark(("SweepBuild/" + std::string(scene)).c_str(), buildSweep, std::string(scene));
    return 0;
}();

}  // namespace
}  // namespace vfc::bench
