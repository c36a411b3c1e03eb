#include "app/viewer/viewer_session.h"

#include "app/common/scene_source.h"
#include "app/viewer/key_map.h"
#include "app/viewer/viewer_options.h"
#include "camera/default_viewpoint.h"
#include "camera/orientation.h"
#include "camera/path_io.h"
#include "camera/path_sampling.h"
#include "occlusion/occluder_registry.h"
#include "vfc/cull/registry.h"
#include "vfc/cull/vfc_options.h"

#include <algorithm>
#include <chrono>
#include <numbers>

namespace vfc {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;
constexpr double kLoadErrorSeconds = 10.0;  // how long a failed open stays on screen

uint32_t allowedOptions(const std::string& name) {
    const CullerInfo* c = findCuller(name);
    return c ? c->options : 0;
}

SceneInfo::Tree treeInfo(const SceneHierarchy& h) {
    return {h.bvh.nodeCount(), h.bvh.leafCount(), h.bvh.maxDepth};
}

// Every occluder spec with the description of its name, for the Culling panel's list.
std::vector<OccluderChoice> occluderChoices() {
    std::vector<OccluderChoice> out;
    for (const std::string& spec : allOccluderSpecs())
        for (const OccluderInfo& i : occluderInfos())
            if (spec.substr(0, spec.find(':')) == i.name) out.push_back({spec, i.description});
    return out;
}

}  // namespace

bool ViewerSession::init(Scene scene, const ViewerOptions& o, double aspect, std::string& error) {
    scene_ = std::move(scene);
    hierarchyKind_ = o.hierarchy;
    vsync_ = o.vsync;
    bindings_ = keyBindingHelp();
    occluderChoices_ = occluderChoices();
    goToDefaultView(aspect);
    files_.addInput("--script", o.script);
    files_.addInput("SCENE", existingFile(o.scene));
    for (const std::string& f : scene_.sideFiles) files_.addInput("SCENE's buffer or image", f);
    files_.addInput("--camera-path", o.cameraPath);
    if (auto e = files_.collision("--timings", o.timings)) {
        error = *e;
        return false;
    }
    files_.addOutput("--timings", o.timings);
    if (!o.cameraPath.empty()) {
        CameraPath path;
        if (auto e = readCameraPath(o.cameraPath, path)) {
            error = *e;
            return false;
        }
        // Stepped, the path is sampled as a headless capture samples it: one frame per keyframe,
        // evenly spaced in time (a recorded path's keyframes are not), so both see the same poses.
        if (o.stepPath) path = samplePath(path, static_cast<int>(path.keys.size()));
        player_.emplace(std::move(path), true, o.stepPath ? PlayClock::KeyframePerFrame : PlayClock::RealTime);
    }
    if (auto e = setCuller(o.culler)) {
        error = *e;
        return false;
    }
    if (auto e = setOccluder(o.occlusion)) {
        error = *e;
        return false;
    }
    if (o.animate) {
        if (auto e = setFlag(ViewFlag::Animate, true)) {
            error = "--animate: " + *e;
            return false;
        }
    }
    return true;
}

void ViewerSession::goToDefaultView(double aspect) {
    const Viewpoint vp = defaultViewpoint(scene_, hierarchyKind_, aspect);
    fovY_ = vp.fovY;
    near_ = vp.nearDist;
    far_ = vp.farDist;
    rig_.setHome(vp.pose);
    rig_.setPose(vp.pose);
    const CullHierarchy& h = hierarchy().bvh;
    if (h.nodeCount() == 0 || h.aabb[0].empty() || !isFinite(h.aabb[0])) return;
    // Orbiting (Tab) turns about the model's centre, and the fly speed comes from its size, as
    // framing (F) would set them.
    const glm::dvec3 lo(h.aabb[0].min), hi(h.aabb[0].max);
    rig_.orbit().setPose(vp.pose, glm::length(0.5 * (lo + hi) - vp.pose.position));
    rig_.fly().setSpeed(std::max(glm::length(hi - lo), 1e-3) / 10.0);
}

std::optional<std::string> ViewerSession::setCuller(const std::string& spec) {
    std::string error;
    auto c = createCuller(spec, error);
    if (!c) return error;
    // A new culler starts with empty temporal caches: what a change from a panel must do.
    c->bind(hierarchy().bvh);
    culler_ = std::move(c);
    cullerName_ = std::string(cullerNameOf(spec));
    const auto opts = spec.find(':') == std::string::npos
                          ? std::optional<uint32_t>(0)
                          : parseVfcOptions(spec.substr(spec.find(':') + 1), allowedOptions(cullerName_), error);
    options_ = opts.value_or(0);
    cullHistory_.clear();
    return std::nullopt;
}

std::optional<std::string> ViewerSession::setCompare(const std::string& spec) {
    compareHistory_.clear();
    if (spec.empty()) {
        compare_.reset();
        compareSpec_.clear();
        return std::nullopt;
    }
    std::string error;
    auto c = createCuller(spec, error);
    if (!c) return error;
    c->bind(hierarchy().bvh);
    compare_ = std::move(c);
    compareSpec_ = compare_->spec();
    return std::nullopt;
}

std::optional<std::string> ViewerSession::setOccluder(const std::string& spec) {
    std::string next = spec;
    if (next.empty()) {
        const auto specs = allOccluderSpecs();
        const auto at = std::find(specs.begin(), specs.end(), occluder_ ? occluder_->spec() : "");
        next = at == specs.end() || at + 1 == specs.end() ? specs.front() : *(at + 1);
    }
    std::string error;
    auto o = createOccluder(next, error);
    if (!o) return error;
    occluder_ = std::move(o);
    occluderReady_ = false;
    initError_.reset();
    return std::nullopt;
}

void ViewerSession::submissionChanged(SubmitMode mode) {
    submitMode_ = mode;
    if (auto e = setOccluder(occluder_->spec())) status_ = *e;
}

void ViewerSession::restartMotion() {
    motion_.reset();
    if (animate_) motion_.emplace(scene_, hierarchyKind_);
    effects.motionRestarted = true;
    rebind();
}

void ViewerSession::rebind() {
    // The last frame's leaf sets name leaves of the hierarchy (or scene) being replaced.
    visible_ = compareVisible_ = drawn_ = VisibleSet{};
    verdicts_.clear();
    if (auto e = setCuller(formatCullerSpec(cullerName_, options_))) status_ = *e;
    if (compare_) (void)setCompare(compareSpec_);
    // Last frame's leaves belong to the other hierarchy (or scene): judge the next frame afresh.
    occluder_->invalidate();
}

Scene ViewerSession::replaceScene(Scene scene, double aspect) {
    motion_.reset();  // it points into the scene being replaced
    std::swap(scene_, scene);
    for (const std::string& f : scene_.sideFiles) files_.addInput("opened scene's buffer or image", f);
    // The path, recording and frozen view were in the old scene's coordinates.
    player_.reset();
    playedPose_.reset();
    recorder_ = PathRecorder{};
    recording_ = frozen_ = false;
    visible_ = compareVisible_ = drawn_ = VisibleSet{};
    verdicts_.clear();
    stats_ = compareStats_ = CullStats{};
    occlusionStats_ = OcclusionStats{};
    // The occluder holds the old scene's buffers: initialized again with the new scene's.
    occluderReady_ = false;
    initError_.reset();
    frameHistory_.clear();
    stageHistory_.clear();
    const bool stopped = animate_ && scene_.animation.empty();
    if (stopped) animate_ = false;
    // A scene without a rebuilt tree is culled in its authored one, and the panel says so.
    const bool authoredOnly = hierarchyKind_ == HierarchyKind::Rebuilt && !scene_.hasRebuilt();
    if (authoredOnly) hierarchyKind_ = HierarchyKind::Authored;
    restartMotion();
    goToDefaultView(aspect);
    loadError_.clear();
    status_ = "opened " + scene_.source + (stopped ? " (nothing in it moves: animation off)" : "") +
              (authoredOnly ? " (it has no rebuilt hierarchy: the authored one is culled)" : "");
    return scene;
}

void ViewerSession::loadFailed(const std::string& error) {
    loadError_ = error;
    loadErrorAt_ = now_;
    status_ = error;
}

void ViewerSession::applyPose(const glm::dvec3& position, double yaw, double pitch) {
    rig_.setPose(CameraPose{position, orientationFromYawPitch(yaw, pitch)});
}

void ViewerSession::update(const InputState& in, double now) {
    now_ = now;
    if (player_) {
        player_->paused = paused_;
        player_->update(in.dt);
        const Keyframe k = player_->current();
        playedPose_ = k.pose;
        // Objects move with the path's time: a stepped path poses them as a capture of it does.
        animationSeconds_ = k.t;
        // The rig follows, to take over where playback ends.
        rig_.setPose(k.pose);
        if (k.fovY) fovY_ = *k.fovY;
        if (player_->finished()) player_.reset();
    } else {
        playedPose_.reset();
        rig_.update(in);
        if (!paused_) animationSeconds_ += in.dt;
    }
    if (recording_) recorder_.record(now, viewPose(), fovY_);
}

bool ViewerSession::cull(double aspect, std::string& error) {
    occludedThisFrame_ = false;
    projection_ = Projection::perspective(fovY_, aspect, near_, far_);
    const CameraPose pose = cullPose();
    const Projection& proj = frozen_ ? frozenProjection_ : projection_;
    refitMicros_ = 0.0;
    if (motion_) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto changed = motion_->poseAt(animationSeconds_);
        culler_->volumesChanged(motion_->hierarchy().bvh, changed);
        if (compare_) compare_->volumesChanged(motion_->hierarchy().bvh, changed);
        refitMicros_ = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    }
    const CullHierarchy& h = hierarchy().bvh;
    if (auto e = makeFrustum(pose, proj, h.coordinateBound, frustum_)) {
        error = *e;
        return false;
    }
    culler_->recordVerdicts(bounds_ ? &verdicts_ : nullptr);
    if (!bounds_) verdicts_.clear();
    timedCull(*culler_, frustum_, visible_, &stats_);
    cullHistory_.push(stats_.cullMicros);
    if (compare_) {
        timedCull(*compare_, frustum_, compareVisible_, &compareStats_);
        compareHistory_.push(compareStats_.cullMicros);
        setsAgree_ = compareVisible_ == visible_;
    }
    return true;
}

bool ViewerSession::occlude(const SceneGpu& gpu, int width, int height, std::string& error) {
    if (!occluderReady_ && !initError_) {
        if (occluder_->init(scene_, gpu, error))
            occluderReady_ = true;
        else
            initError_ = error;
    }
    if (initError_) {
        error = *initError_;
        drawn_ = visible_;
        occlusionStats_ = OcclusionStats{};
        return false;
    }
    // The culling camera's view, as culled: while frozen the observer sees what was judged there.
    const OcclusionView view{&hierarchy(), cullPose(), frozen_ ? frozenProjection_ : projection_, width, height};
    occludedThisFrame_ = occluder_->occlude(view, visible_, drawn_, &occlusionStats_, error);
    return occludedThisFrame_;
}

std::optional<glm::vec4> ViewerSession::cutawayPlane() const {
    if (!frozen_ || !cutaway_) return std::nullopt;
    // Keeps y <= eye height: the scenes are Y-up (glTF's convention, and the built-in scenes').
    return glm::vec4(0.0f, -1.0f, 0.0f, static_cast<float>(frozenPose_.position.y));
}

void ViewerSession::recordFrameTimes(double frameMs, std::optional<double> gpuMs, const DrawCounters& draw) {
    frameMs_ = frameMs;
    gpuMs_ = gpuMs;
    draw_ = draw;
    frameHistory_.push(frameMs);
}

void ViewerSession::fillModel(UiModel& m) {
    m.cullerSpec = culler_->spec();
    m.cullerName = cullerName_;
    m.options = options_;
    m.allowedOptions = allowedOptions(cullerName_);
    m.hierarchy = hierarchyKind_;
    m.stats = stats_;
    m.occlusionSpec = occluder_->spec();
    m.occlusion = occlusionStats_;
    m.occluders = occluderChoices_;
    // The gpu submission's compute pass culls further (its count arrives with the frame's counters).
    m.leavesDrawn = drawn_.leafCount() - std::min<uint64_t>(drawn_.leafCount(), draw_.gpuCulledLeaves);
    m.submitMode = std::string(submitModeName(submitMode_));
    m.drawCalls = draw_.drawCalls;
    m.drawCommands = draw_.commands;
    m.trianglesDrawn = draw_.triangles;
    m.frameMs = frameMs_;
    m.submitMs = draw_.submitMs;
    m.gpuMs = gpuMs_;
    m.frameHistory = &frameHistory_;
    m.cullHistory = &cullHistory_;
    m.stageHistory = &stageHistory_;
    m.compareSpec = compareSpec_;
    m.compareStats = compareStats_;
    m.setsAgree = setsAgree_;
    m.compareHistory = &compareHistory_;
    m.scene.name = scene_.name;
    m.scene.source = scene_.source;
    m.scene.drawItems = scene_.drawItems.size();
    m.scene.materials = scene_.materials.size();
    m.scene.textures = scene_.textures.size();
    m.scene.vertices = scene_.vertices.size();
    m.scene.triangles = scene_.triangleCount;
    m.scene.authored = treeInfo(scene_.authored);
    m.scene.rebuilt = treeInfo(scene_.rebuilt);
    m.canAnimate = !scene_.animation.empty();
    m.animating = motion_.has_value();
    m.animationSeconds = animationSeconds_;
    m.refitMicros = refitMicros_;
    m.pose = viewPose();
    m.orbit = rig_.mode() == NavigationMode::Orbit;
    m.speed = rig_.fly().speed();
    m.fovDeg = fovY_ / kRad;
    m.nearDist = near_;
    m.farDist = far_;
    m.recording = recording_;
    m.recordedKeys = recorder_.path().keys.size();
    m.playing = player_.has_value();
    m.paused = paused_;
    m.playTime = player_ ? player_->time() : 0.0;
    m.playDuration = player_ ? player_->path().duration() : 0.0;
    m.frozen = frozen_;
    m.showFrustum = showFrustum_;
    m.showBounds = bounds_;
    m.cutaway = cutaway_;
    m.overlay = overlay_;
    m.help = help_;
    m.vsync = vsync_;
    m.status = status_;
    m.loadingFile = loadJob_.running() ? loadJob_.file() : "";
    m.loadingSeconds = loadJob_.elapsedSeconds();
    m.loadError = now_ - loadErrorAt_ < kLoadErrorSeconds ? loadError_ : "";
    m.bindings = bindings_;
}

}  // namespace vfc
