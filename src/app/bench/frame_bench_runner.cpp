#include "app/bench/frame_bench_runner.h"

#include <chrono>

#include "gl/gl_loader.h"
#include "gl/item_id_render.h"
#include "gl/render_target.h"
#include "gl/renderer.h"
#include "occlusion/occluder_registry.h"
#include "vfc/cull/registry.h"
#include "vfc/math/frustum.h"

namespace vfc {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// One combination's own pipeline: its temporal state (TR coherency, the occluder's previous frame)
// follows only its own frame sequence.
struct Pipeline {
    std::unique_ptr<Culler> culler;
    std::unique_ptr<Occluder> occluder;
    Renderer* renderer;  // the combination's submission
};

// What one frame of a capture costs: frustum + cull + occlusion + draw + glFinish.
struct FrameStep {
    const SceneHierarchy& h;
    RenderTarget& target;
    int width, height;
    bool depthSeed;
    VisibleSet visible, drawn;

    bool run(Pipeline& p, const CaptureView& v, FrameRecord& r, std::string& error) {
        const auto t0 = Clock::now();
        Frustum frustum;
        if (auto e = makeFrustum(v.pose, v.projection, h.bvh.coordinateBound, frustum)) {
            error = *e;
            return false;
        }
        timedCull(*p.culler, frustum, visible, &r.cull);
        target.bind();
        if (!p.occluder->occlude(OcclusionView{&h, v.pose, v.projection, width, height}, visible,
                                 drawn, &r.occlusion, error))
            return false;
        const auto t1 = Clock::now();
        p.renderer->draw(h, drawn, v.pose, v.projection, r.draw, depthSeed ? p.occluder->depthSeed() : nullptr);
        // Software GL renders asynchronously: the frame is done when glFinish returns.
        glFinish();
        r.drawMs = msSince(t1);
        r.frameMs = msSince(t0);
        // gpu: the compute passes' counts, once the frame is done (outside its time, as the capture).
        p.renderer->readGpuCounters(r.draw);
        return true;
    }
};

}  // namespace

const FrameBenchCombo* FrameBenchCell::find(size_t culler, std::string_view occluder, size_t submit) const {
    for (const FrameBenchCombo& c : combos)
        if (c.culler == culler && occluders[c.occluder] == occluder && c.submit == submit) return &c;
    return nullptr;
}

const FrameBenchCombo* FrameBenchCell::find(size_t culler, size_t occluder, std::string_view submit) const {
    for (const FrameBenchCombo& c : combos)
        if (c.culler == culler && c.occluder == occluder && submitNames[c.submit] == submit) return &c;
    return nullptr;
}

bool FrameBench::init(std::string& error) {
    context_ = createHeadlessContext(HeadlessBackend::Auto, error);
    return context_ != nullptr;
}

bool FrameBench::measure(const Scene& scene, HierarchyKind kind,
                         const std::vector<CaptureView>& views, int width, int height, int repeats,
                         FrameBenchCell& cell,
                         const std::function<void(const std::string&)>& progress,
                         std::string& error) {
    const SceneHierarchy& h = scene.hierarchy(kind);
    RenderTarget target;
    ItemIdRenderer oracle;
    if (!target.create(width, height, error) || !oracle.init(scene, error)) return false;
    // One renderer (and its own upload of the scene) per submission.
    std::vector<std::unique_ptr<Renderer>> renderers;
    cell.submitNames.clear();
    for (SubmitMode mode : cell.submits) {
        renderers.push_back(std::make_unique<Renderer>());
        if (!renderers.back()->init(scene, mode, error)) return false;
        cell.submitNames.emplace_back(submitModeName(renderers.back()->submitMode()));
    }
    std::vector<Pipeline> pipelines;
    cell.combos.clear();
    for (size_t c = 0; c < cell.cullers.size(); ++c)
        for (size_t k = 0; k < cell.occluders.size(); ++k)
            for (size_t s = 0; s < renderers.size(); ++s) {
                Pipeline p{createCuller(cell.cullers[c], error), createOccluder(cell.occluders[k], error),
                           renderers[s].get()};
                if (!p.culler || !p.occluder || !p.occluder->init(scene, renderers[s]->gpu(), error)) return false;
                p.culler->bind(h.bvh);
                pipelines.push_back(std::move(p));
                cell.combos.push_back(FrameBenchCombo{c, k, s, {}, {}});
            }
    auto frameError = [&](size_t f) {
        error = "frame " + std::to_string(f) + ": " + error;
        return false;
    };
    // The oracle, untimed: it draws every leaf of the hierarchy unculled.
    cell.trulyVisible.clear();
    ItemIdFrame ids;
    for (size_t f = 0; f < views.size(); ++f) {
        if (!oracle.render(h, views[f].pose, views[f].projection, width, height, ids, error))
            return frameError(f);
        cell.trulyVisible.push_back(ids.visibleLeaves.size());
    }
    FrameStep step{h, target, width, height, depthSeed_, {}, {}};
    FrameRecord r;
    // Warm-up, one frame each: first-use shader compiles and cold caches stay out of the numbers
    // (each round invalidates the state it leaves).
    for (Pipeline& p : pipelines)
        if (!views.empty() && !step.run(p, views[0], r, error)) return frameError(0);
    for (int round = 0; round < repeats; ++round) {
        // Every combination runs the whole path before the next starts (the occluder's temporal
        // state builds up over the path as in a capture); machine noise between rounds hits them
        // alike.
        for (size_t k = 0; k < pipelines.size(); ++k) {
            Pipeline& p = pipelines[k];
            p.culler->invalidate();
            p.occluder->invalidate();
            auto& records = cell.combos[k].rounds.emplace_back();
            auto& drawn = cell.combos[k].leavesDrawn.emplace_back();
            for (size_t f = 0; f < views.size(); ++f) {
                r = FrameRecord{};
                r.frame = static_cast<int>(f);
                r.culler = cell.combos[k].culler;
                r.occluder = cell.combos[k].occluder;
                r.t = views[f].t;
                r.pose = views[f].pose;
                r.fovY = views[f].projection.fovY();
                if (!step.run(p, views[f], r, error)) return frameError(f);
                records.push_back(r);
                drawn.push_back(leavesDrawn(r));
            }
        }
        if (progress)
            progress("round " + std::to_string(round + 1) + "/" + std::to_string(repeats));
    }
    return true;
}

}  // namespace vfc
