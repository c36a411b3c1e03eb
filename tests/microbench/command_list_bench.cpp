// The CPU side of the batched submission (docs/drawing.md): building the indirect command list of
// a frame's visible set, chunk by chunk, as IndirectSubmitter does into its mapped buffers (here
// plain arrays). The visible sets are simd-aabb's from each built-in scene's first viewpoint; on a
// GPU this, not the per-item draw calls, is what a frame's submission costs the CPU.
#include "bench_support.h"

#include "draw/indirect_commands.h"
#include "scene/builtin_scenes.h"

#include <map>
#include <vector>

namespace vfc::bench {
namespace {

struct Frame {
    Scene scene;
    VisibleSet visible;
};

const Frame& frame(const std::string& sceneName) {
    static std::map<std::string, Frame> cache;
    if (auto it = cache.find(sceneName); it != cache.end()) return it->second;
    Frame f;
    if (!makeBuiltinScene(sceneName, kDefaultSceneSeed, f.scene)) throw std::runtime_error("no scene " + sceneName);
    const CullHierarchy& h = f.scene.authored.bvh;
    const Viewpoint& vp = f.scene.viewpoints.at(0);
    const Projection proj = Projection::perspective(vp.fovY, 16.0 / 9.0, vp.nearDist, vp.farDist);
    auto culler = createOrThrow("simd-aabb");
    culler->bind(h);
    culler->cull(makeOrThrow(vp.pose, proj, h.coordinateBound), f.visible, nullptr);
    return cache.emplace(sceneName, std::move(f)).first->second;
}

void buildList(benchmark::State& state, const std::string& sceneName) {
    const Frame& f = frame(sceneName);
    const SceneHierarchy& h = f.scene.authored;
    std::vector<IndirectCommand> commands(1 << 16);
    std::vector<uint32_t> instances(1 << 16);
    std::vector<CommandBatch> batches;
    uint64_t items = 0;
    for (auto _ : state) {
        CommandListBuilder builder(f.scene, h, f.visible.ranges(), true);
        items = 0;
        while (!builder.done()) {
            items += builder.next(commands, instances, batches).instances;
            benchmark::DoNotOptimize(commands.data());
        }
    }
    state.counters["items"] = double(items);
    state.counters["ns_per_item"] =
        benchmark::Counter(double(items) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

const int kRegistered = [] {
    for (const char* scene : {"factory", "shopfloor", "city"})
        benchmark::RegisterBenchmark((std::string("CommandList/") + scene).c_str(),
                                     [scene](benchmark::State& s) { buildList(s, scene); })
            ->Unit(benchmark::kMillisecond);
    return 0;
}();

}  // namespace
}  // namespace vfc::bench
