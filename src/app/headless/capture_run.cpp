#include "app/headless/capture_run.h"

#include "app/cli/command_parser.h"
#include "app/common/atomic_file.h"
#include "app/common/process_memory.h"
#include "app/headless/frame_watchdog.h"
#include "app/headless/frame_writer.h"
#include "app/headless/image_compare.h"
#include "vfc/cull/registry.h"
#include "gl/gl_loader.h"
#include "gl/image_file.h"
#include "gl/readback.h"
#include "gl/render_target.h"
#include "gl/renderer.h"
#include "app/headless/headless_hud.h"
#include "occlusion/occluder_registry.h"
#include "vfc/math/frustum.h"
#include "vfc/scene/scene_motion.h"

#include <optional>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace vfc {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// Shows progress about once a second on stderr (long software-GL runs must not look hung).
class Progress {
public:
    Progress(int total, bool quiet) : total_(total), quiet_(quiet) {}
    void frameDone(int done) {
        if (quiet_) return;
        const auto now = Clock::now();
        if (done != total_ && now - last_ < std::chrono::seconds(1)) return;
        last_ = now;
        const double s = std::chrono::duration<double>(now - start_).count();
        std::fprintf(stderr, "vfcview: frame %d/%d (%.0f%%), %.1f frames/s\n", done, total_,
                     100.0 * done / total_, s > 0 ? done / s : 0.0);
    }

private:
    int total_;
    bool quiet_;
    Clock::time_point start_ = Clock::now(), last_ = Clock::now();
};

// Compares `frame` (written to `path`) with the baseline of the same file name; on a mismatch
// writes <stem>.diff.png next to it. True when they match.
bool checkReference(const HeadlessOptions& o, const std::string& path, const Image& frame) {
    namespace fs = std::filesystem;
    const fs::path baseline = fs::path(o.reference) / fs::path(path).filename();
    std::string error;
    const auto expected = readPng(baseline.string(), error);
    if (!expected) {
        std::fprintf(stderr, "vfcview: reference mismatch: %s (baseline missing or unreadable; frame written to %s)\n",
                     cli::oneLine(error).c_str(), cli::oneLine(path).c_str());
        return false;
    }
    const ImageDiff d = compareImages(frame, *expected, o.referenceTolerance);
    if (d.sameSize && d.fraction() <= o.referenceThreshold) return true;
    const fs::path diffPath = fs::path(path).replace_extension(".diff.png");
    const auto png = encodePng(diffImage(frame, *expected, o.referenceTolerance));
    const auto writeError =
        writeFileAtomically(diffPath.string(), std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
    if (!d.sameSize)
        std::fprintf(stderr, "vfcview: reference mismatch: %s is %dx%d, %s is %dx%d\n", cli::oneLine(path).c_str(),
                     frame.width, frame.height, cli::oneLine(baseline.string()).c_str(), expected->width, expected->height);
    else
        std::fprintf(stderr, "vfcview: reference mismatch: %s differs from %s in %.4f%% of pixels (max delta %d)%s%s\n",
                     cli::oneLine(path).c_str(), cli::oneLine(baseline.string()).c_str(), 100.0 * d.fraction(),
                     d.maxChannelDelta, writeError ? "" : ", diff: ", writeError ? "" : cli::oneLine(diffPath.string()).c_str());
    return false;
}

}  // namespace

int runCapture(const HeadlessOptions& o, const Scene& scene, const std::vector<CaptureView>& views,
               CaptureContext& ctx, CaptureResult& result) {
    auto fail = [&](std::string why) {
        result.error = std::move(why);
        return 2;
    };
    std::string error;
    const auto context = createHeadlessContext(o.backend, error);
    if (!context) return fail(error);
    const GlInfo info = currentGlInfo();
    ctx.glVendor = info.vendor;
    ctx.glRenderer = info.renderer;
    ctx.glVersion = info.version;
    ctx.backend = context->backendName();

    RenderTarget target;
    if (!target.create(o.width, o.height, error)) return fail(error);
    Renderer renderer;
    if (!renderer.init(scene, o.submit, error)) return fail(error);
    const bool seeded = depthSeedWanted(o.depthSeed);
    ctx.submit = std::string(submitModeName(renderer.submitMode()));
    ctx.gpuTimer = renderer.gpuTimingAvailable() ? "GL_TIME_ELAPSED" : "unavailable (software renderer)";

    // --animate: the cullers, occluders and renderer see a copy of the hierarchy, refit each frame.
    std::optional<SceneMotion> motion;
    if (o.animate) motion.emplace(scene, o.hierarchy);
    const SceneHierarchy& h = motion ? motion->hierarchy() : scene.hierarchy(o.hierarchy);
    std::vector<std::unique_ptr<Culler>> cullers;
    for (const std::string& spec : o.cullers) {
        cullers.push_back(createCuller(spec, error));
        if (!cullers.back()) return fail(error);
        cullers.back()->bind(h.bvh);
    }
    // Each culler has its own occluders: an occluder's temporal state follows one frame sequence.
    std::vector<std::vector<std::unique_ptr<Occluder>>> occluders(cullers.size());
    for (auto& perCuller : occluders)
        for (const std::string& spec : o.occluders) {
            perCuller.push_back(createOccluder(spec, error));
            if (!perCuller.back() || !perCuller.back()->init(scene, renderer.gpu(), error)) return fail(error);
        }
    std::optional<OutputTemplate> output;
    if (!o.output.empty() && !(output = parseOutputTemplate(o.output, error))) return fail(error);

    FrameWatchdog watchdog(o.frameTimeoutSeconds);
    // PNG encoding, writing and the reference comparison run on a writer thread, in frame order,
    // while the loop renders the next frames (at most kQueuedFrames images wait in memory). Its
    // first error stops the run: later frames are never written, and every file goes through a
    // temporary + rename, so nothing half-written is left looking complete.
    constexpr size_t kQueuedFrames = 4;
    int referenceMismatches = 0;  // touched by the writer thread only, read after finish()
    std::optional<FrameWriter> writer;
    if (output)
        writer.emplace(kQueuedFrames, [&o, &referenceMismatches](const FrameJob& job) -> std::optional<std::string> {
            const auto png = encodePng(job.image);
            if (png.empty()) return "cannot encode " + job.path + " as PNG";
            if (auto e = writeFileAtomically(job.path,
                                             std::string_view(reinterpret_cast<const char*>(png.data()), png.size())))
                return e;
            if (!o.reference.empty() && !checkReference(o, job.path, job.image)) ++referenceMismatches;
            return std::nullopt;
        });
    VisibleSet visible, drawn;
    Frustum frustum;
    auto occlusionView = [&](const CaptureView& v) { return OcclusionView{&h, v.pose, v.projection, o.width, o.height}; };
    // Poses what moves at `v`'s time, for every stage: matrices, the cullers' volumes.
    auto moveObjects = [&](const CaptureView& v) {
        if (!motion) return;
        const auto changed = motion->poseAt(v.t);
        renderer.objectsMoved(h, motion->transforms(), motion->movedTransforms(), changed);
        for (auto& c : cullers) c->volumesChanged(h.bvh, changed);
    };
    if (!views.empty()) moveObjects(views[0]);
    // Warm-up: first-use shader compiles and cold caches (OpenSceneGraph#1068) stay out of the
    // numbers; the cullers' and occluders' temporal state is dropped afterwards so warm-up changes
    // no count.
    for (int w = 0; w < o.warmup && !views.empty(); ++w) {
        watchdog.arm(-1 - w);
        for (size_t c = 0; c < cullers.size(); ++c) {
            if (auto e = makeFrustum(views[0].pose, views[0].projection, h.bvh.coordinateBound, frustum))
                return fail("frame 0: " + *e);
            cullers[c]->cull(frustum, visible, nullptr);
            for (auto& occluder : occluders[c]) {
                target.bind();
                if (!occluder->occlude(occlusionView(views[0]), visible, drawn, nullptr, error))
                    return fail("frame 0: " + error);
                DrawCounters unused;
                renderer.draw(h, drawn, views[0].pose, views[0].projection, unused,
                              seeded ? occluder->depthSeed() : nullptr);
                glFinish();
            }
        }
        watchdog.disarm();
    }
    for (auto& c : cullers) c->invalidate();
    for (auto& perCuller : occluders)
        for (auto& occluder : perCuller) occluder->invalidate();

    // The overlay appears in captured frames only when asked; timings exclude it.
    std::optional<HeadlessHud> hud;
    if (o.hud) hud.emplace(o.width, o.height);
    const bool frustumOnly = o.occluders.size() == 1 && o.occluders[0] == "none";
    Progress progress(static_cast<int>(views.size()), o.quiet);
    for (size_t f = 0; f < views.size(); ++f) {
        const CaptureView& view = views[f];
        const int frame = static_cast<int>(f);
        watchdog.arm(frame);
        const auto tMove = Clock::now();
        moveObjects(view);
        const double refitMs = motion ? msSince(tMove) : 0.0;
        for (size_t c = 0; c < cullers.size(); ++c) {
            // Culled once per frame and culler (its temporal state sees each frame once); each
            // occluder then works on the same frustum-visible set.
            const auto t0 = Clock::now();
            if (auto e = makeFrustum(view.pose, view.projection, h.bvh.coordinateBound, frustum))
                return fail("frame " + std::to_string(frame) + ": " + *e);
            CullStats cullStats;
            timedCull(*cullers[c], frustum, visible, &cullStats);
            const double cullMs = msSince(t0);
            for (size_t k = 0; k < occluders[c].size(); ++k) {
                FrameRecord r;
                r.frame = frame;
                r.culler = c;
                r.occluder = k;
                r.t = view.t;
                r.pose = view.pose;
                r.fovY = view.projection.fovY();
                r.cull = cullStats;
                r.refitMicros = refitMs * 1000.0;
                const auto t1 = Clock::now();
                target.bind();
                if (!occluders[c][k]->occlude(occlusionView(view), visible, drawn, &r.occlusion, error))
                    return fail("frame " + std::to_string(frame) + ": " + error);
                const auto t2 = Clock::now();
                renderer.draw(h, drawn, view.pose, view.projection, r.draw,
                              seeded ? occluders[c][k]->depthSeed() : nullptr);
                // Software GL renders asynchronously: the frame is done when glFinish returns.
                glFinish();
                r.drawMs = msSince(t2);
                // gpu: the compute passes' counts, 16 bytes, once the frame is done anyway.
                renderer.readGpuCounters(r.draw);
                r.frameMs = refitMs + cullMs + msSince(t1);
                r.gpuMs = renderer.gpuMs(true);
                const std::string label = frustumOnly ? o.cullers[c] : o.cullers[c] + "+" + o.occluders[k];
                if (hud)
                    hud->draw(o.cullers[c], o.occluders[k], submitModeName(renderer.submitMode()), r, leavesDrawn(r), scene.triangleCount,
                              scene.drawItems.size());
                if (!o.dumpVisible.empty()) result.visible.add(frame, label, h.bvh, drawn);
                if (output) {
                    const auto t3 = Clock::now();
                    Image image = readPixels(target.width(), target.height());
                    r.readbackMs = msSince(t3);
                    // write_ms: handing the frame to the writer, including any wait for a free slot
                    // (so a writer slower than the renderer still shows up here).
                    const auto t4 = Clock::now();
                    if (!writer->push({expandOutputTemplate(*output, frame, o.cullers[c], o.occluders[k]),
                                       std::move(image)}))
                        return fail(writer->error());
                    r.writeMs = msSince(t4);
                }
                r.rssMib = static_cast<double>(residentBytes()) / (1024.0 * 1024.0);
                // Kept only for the files made from them, so a long run without them holds
                // nothing per frame (tests/soak measures exactly that).
                if (!o.timings.empty() || !o.summary.empty()) result.records.push_back(r);
            }
        }
        watchdog.disarm();
        progress.frameDone(frame + 1);
    }
    ctx.gpuSceneBytes = renderer.gpu().bufferBytes();
    ctx.gpuStreamBytes = renderer.streamBufferBytes();
    if (writer) {
        // The last frames are still being written: the watchdog covers that wait too.
        watchdog.arm(views.empty() ? 0 : static_cast<int>(views.size()) - 1);
        const bool written = writer->finish();
        watchdog.disarm();
        if (!written) return fail(writer->error());
        result.referenceMismatches = referenceMismatches;
    }
    return result.referenceMismatches ? 1 : 0;
}

}  // namespace vfc
