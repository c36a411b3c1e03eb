#pragma once
// The viewer's state and what commands do to it: the scene, the culler (and a second one to
// compare with), the occlusion stage behind it, the camera rig, the frozen culling camera, path
// recording and playback, and the per-frame statistics. No window system and no GL calls of its
// own (only its occluder draws, into its own buffers): the loop in viewer_app.cpp feeds it input
// and commands, asks it to cull and occlude, and draws what it says.

#include "app/common/distinct_files.h"
#include "camera/camera_rig.h"
#include "app/viewer/scene_load_job.h"
#include "camera/path_recorder.h"
#include "draw/submit_mode.h"
#include "gl/draw_counters.h"
#include "gl/scene_gpu.h"
#include "occlusion/occluder.h"
#include "vfc/cull/culler.h"
#include "vfc/math/frustum.h"
#include "app/viewer/scene_viewport.h"
#include "vfc/scene/scene.h"
#include "vfc/scene/scene_motion.h"
#include "ui/frame_stages.h"
#include "ui/panels.h"
#include "ui/stats_history.h"
#include "ui/ui_model.h"
#include "ui/viewer_command.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vfc {

struct ViewerOptions;

class ViewerSession {
public:
    // Takes the scene; sets up the camera at the scene's default viewpoint (framed for a view of
    // `aspect`, width / height) and the culler.
    bool init(Scene scene, const ViewerOptions& o, double aspect, std::string& error);

    // Applies one command. Commands for the window (screenshots, resize, vsync, quit) are left
    // in `effects` for the loop. Returns an error line for a command that cannot be carried out.
    [[nodiscard]] std::optional<std::string> apply(const ViewerCommand& c);

    // Advances the camera by one frame: path playback, else the controllers.
    void update(const InputState& in, double now);
    // Culls the view for a framebuffer of `aspect` (width / height). False with `error` set when
    // the view is degenerate (e.g. near >= far).
    bool cull(double aspect, std::string& error);
    // Runs the occlusion stage on the culled set, for a scene viewport of `width` x `height`
    // pixels, from the culling camera; `gpu` is the renderer's (the current scene's buffers). The
    // occluder is (re)initialized here after the scene or the occluder changed. False with
    // `error` when it cannot run: then drawn() is the culled set.
    bool occlude(const SceneGpu& gpu, int width, int height, std::string& error);
    // The occluder's seed for the frame's depth (Renderer::draw), when this frame's occlude()
    // succeeded for the view that is drawn: null while frozen (the observer looks from elsewhere).
    [[nodiscard]] const DepthSeed* depthSeed() {
        return occludedThisFrame_ && !frozen_ ? occluder_->depthSeed() : nullptr;
    }
    // Opening a scene (`open`, a drop, the Scene panel) loads it in the background; the loop
    // takes the finished load and either swaps it in (replaceScene, after which it uploads the
    // new scene) or reports its failure (loadFailed), keeping the scene it has.
    [[nodiscard]] bool loading() const { return loadJob_.running(); }
    [[nodiscard]] std::optional<SceneLoadResult> takeFinishedLoad() { return loadJob_.takeFinished(); }
    // Shows `scene` from its default viewpoint framed for `aspect`, with new cullers (no temporal
    // caches), no frozen view, path or recording, cleared histories. Returns the old scene.
    Scene replaceScene(Scene scene, double aspect);
    void loadFailed(const std::string& error);
    void recordFrameTimes(double frameMs, std::optional<double> gpuMs, const DrawCounters& draw);
    // The submission the renderer runs (indirect, per-leaf or gpu), shown in the Stats panel.
    void setSubmitMode(SubmitMode mode) { submitMode_ = mode; }
    // After the renderer re-uploaded the scene for `mode`: the occluder's depth pass was built for
    // the old buffers, so the occluder starts afresh.
    void submissionChanged(SubmitMode mode);
    // The frame's time split by stage, for the stacked plot.
    void recordStageTimes(const FrameTimes& t) { stageHistory_.push(t); }

    // The side bar's width in framebuffer pixels, as the panels last drew it.
    void setSidebarWidth(int pixels) { sidebarWidth_ = pixels; }
    // Where the scene is drawn (and what its aspect is): the window less the side bar, or all of
    // it with the panels hidden.
    [[nodiscard]] SceneViewport sceneViewport(int fbWidth, int fbHeight) const {
        return vfc::sceneViewport(fbWidth, fbHeight, panels_ ? sidebarWidth_ : 0);
    }

    [[nodiscard]] const Scene& scene() const { return scene_; }
    // The hierarchy culled, occluded and drawn: the scene's, or while its objects move (M,
    // --animate) the motion's copy, refit to this frame's pose.
    [[nodiscard]] const SceneHierarchy& hierarchy() const {
        return motion_ ? motion_->hierarchy() : scene_.hierarchy(hierarchyKind_);
    }
    // While objects move: this frame's pose of them (after cull()); null otherwise.
    [[nodiscard]] const SceneMotion* motion() const { return motion_ ? &*motion_ : nullptr; }
    // This frame's posing, refit and culler updates, µs (0 when nothing moves).
    [[nodiscard]] double refitMicros() const { return refitMicros_; }
    // The culler's leaves, and what the occlusion stage left of them: what the renderer draws.
    [[nodiscard]] const VisibleSet& visible() const { return visible_; }
    [[nodiscard]] const VisibleSet& drawn() const { return drawn_; }
    [[nodiscard]] const OcclusionStats& occlusionStats() const { return occlusionStats_; }
    [[nodiscard]] const std::string& occluderSpec() const { return occluder_->spec(); }
    // The camera: a played path's pose exactly as the path has it (roll included), else the rig's.
    [[nodiscard]] CameraPose viewPose() const { return playedPose_ ? *playedPose_ : rig_.pose(); }
    // The pose culling uses: the frozen one while frozen, else the camera's.
    [[nodiscard]] CameraPose cullPose() const { return frozen_ ? frozenPose_ : viewPose(); }
    [[nodiscard]] const Projection& viewProjection() const { return projection_; }
    [[nodiscard]] const Frustum& cullFrustum() const { return frustum_; }
    [[nodiscard]] const std::vector<uint8_t>& verdicts() const { return verdicts_; }
    [[nodiscard]] const CullStats& stats() const { return stats_; }
    // The second culler of the Compare panel: its spec (empty when off) and this frame's counters.
    [[nodiscard]] const std::string& compareSpec() const { return compareSpec_; }
    [[nodiscard]] const CullStats& compareStats() const { return compareStats_; }
    [[nodiscard]] std::string cullerSpec() const { return culler_->spec(); }
    [[nodiscard]] bool showBounds() const { return bounds_; }
    [[nodiscard]] bool showFrustum() const { return showFrustum_ && frozen_; }
    // The observer's cut-away (frozen only): the world-space plane above which nothing is drawn,
    // at the culling camera's eye height, so that an observer above sees what culling kept.
    [[nodiscard]] std::optional<glm::vec4> cutawayPlane() const;
    [[nodiscard]] bool showPanels() const { return panels_; }
    [[nodiscard]] bool showHelp() const { return help_; }
    [[nodiscard]] bool vsync() const { return vsync_; }
    void fillModel(UiModel& m);
    void setStatus(std::string s) { status_ = std::move(s); }

    // Window effects of the commands applied since the loop last took them.
    struct Effects {
        std::vector<cmd::Screenshot> screenshots;
        std::vector<std::string> layoutDumps;
        std::optional<cmd::Resize> resize;
        // A submission to switch the renderer to: the loop re-uploads the scene for it, then calls
        // submissionChanged().
        std::optional<SubmitMode> submit;
        // Objects started or stopped moving, or the moving hierarchy was replaced: the renderer's
        // per-hierarchy GPU tables and (when stopped) its matrices go back to the scene's.
        bool motionRestarted = false;
        bool vsyncChanged = false, quit = false;
    } effects;

private:
    std::optional<std::string> setCuller(const std::string& spec);
    std::optional<std::string> setCompare(const std::string& spec);
    // Empty `spec`: the spec after the current one in allOccluderSpecs(), wrapping around.
    std::optional<std::string> setOccluder(const std::string& spec);
    std::optional<std::string> setFlag(ViewFlag f, std::optional<bool> value);
    void rebind();
    // Makes (or drops) the motion for the current scene and hierarchy, then rebinds.
    void restartMotion();
    void goToDefaultView(double aspect);
    void applyPose(const glm::dvec3& position, double yaw, double pitch);

    Scene scene_;
    HierarchyKind hierarchyKind_ = HierarchyKind::Authored;
    std::unique_ptr<Culler> culler_, compare_;
    std::string cullerName_, compareSpec_;
    std::unique_ptr<Occluder> occluder_;
    // Init needs the renderer's buffers, so it waits for the next occlude(); a failed init is not
    // retried until the scene or the occluder changes (initError_ is shown meanwhile).
    bool occluderReady_ = false;
    bool occludedThisFrame_ = false;  // occlude() succeeded since the frame's cull()
    std::optional<std::string> initError_;
    uint32_t options_ = 0;
    CameraRig rig_;
    double fovY_ = 0.8, near_ = 0.1, far_ = 1000.0;
    Projection projection_;
    Frustum frustum_;
    bool frozen_ = false;
    CameraPose frozenPose_;
    Projection frozenProjection_;
    PathRecorder recorder_;
    bool recording_ = false;
    double now_ = 0.0;
    std::optional<PathPlayer> player_;
    std::optional<CameraPose> playedPose_;  // while a path plays
    bool paused_ = false;
    bool animate_ = false;
    std::optional<SceneMotion> motion_;  // while animate_ and the scene has joints
    double animationSeconds_ = 0.0, refitMicros_ = 0.0;
    bool bounds_ = false, showFrustum_ = false, panels_ = true, help_ = false, vsync_ = true, cutaway_ = false;
    OverlayMode overlay_ = OverlayMode::Off;

    VisibleSet visible_, compareVisible_, drawn_;
    OcclusionStats occlusionStats_;
    std::vector<OccluderChoice> occluderChoices_;
    std::vector<uint8_t> verdicts_;
    CullStats stats_, compareStats_;
    bool setsAgree_ = true;
    double frameMs_ = 0.0;
    std::optional<double> gpuMs_;
    DrawCounters draw_;
    SubmitMode submitMode_ = SubmitMode::PerLeaf;
    StatsHistory frameHistory_, cullHistory_, compareHistory_;
    FrameStageHistories stageHistory_;
    // Until the panels have drawn once, the default width (at one framebuffer pixel per unit).
    int sidebarWidth_ = static_cast<int>(kSidebarDefaultWidth);
    std::string status_;
    SceneLoadJob loadJob_;
    std::string loadError_;  // the last failed open, shown for a while (loadErrorAt_, seconds)
    double loadErrorAt_ = 0.0;
    std::vector<KeyBindingInfo> bindings_;
    KnownFiles files_;  // what the run reads and writes, which no command's file may replace
};

}  // namespace vfc
