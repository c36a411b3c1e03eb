#pragma once
// What the panels show: a read-only snapshot of the viewer's state, filled by the viewer once per
// frame. Panels read this and emit ViewerCommands; they never change the viewer directly and make
// no GL calls.

#include "occlusion/occlusion_stats.h"
#include "vfc/cull/culler.h"
#include "vfc/math/camera_pose.h"
#include "vfc/scene/scene.h"
#include "ui/frame_stages.h"
#include "ui/stats_history.h"
#include "ui/ui_layout.h"
#include "ui/viewer_command.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vfc {

struct KeyBindingInfo {
    std::string keys;         // "RMB + WASD", "F3"
    std::string description;
};

// An entry of the Culling panel's occlusion list: a spec and its registry description. The viewer
// fills them, so the panels need not link the occluders (which draw).
struct OccluderChoice {
    std::string spec, description;
};

struct SceneInfo {
    std::string name, source;
    size_t drawItems = 0, materials = 0, textures = 0, vertices = 0;
    uint64_t triangles = 0;
    struct Tree {
        uint32_t nodes = 0, leaves = 0, maxDepth = 0;
    } authored, rebuilt;  // rebuilt.nodes == 0: the scene has no separate rebuilt hierarchy
};

struct UiModel {
    // Culling
    std::string cullerSpec;   // as the culler reports it
    std::string cullerName;   // registry name
    uint32_t options = 0, allowedOptions = 0;
    HierarchyKind hierarchy = HierarchyKind::Authored;
    CullStats stats;
    // The occlusion stage behind the culler, this frame's counters and times, and every spec.
    std::string occlusionSpec;
    OcclusionStats occlusion;
    std::vector<OccluderChoice> occluders;
    // What the renderer drew: the occlusion stage's output (the culler's, with occlusion none).
    std::string submitMode;  // how they were submitted: indirect, per-leaf or gpu (docs/drawing.md)
    uint64_t leavesDrawn = 0, drawCalls = 0, drawCommands = 0, trianglesDrawn = 0;
    double frameMs = 0.0, submitMs = 0.0;
    std::optional<double> gpuMs;
    bool gpuTimerAvailable = false;
    const StatsHistory* frameHistory = nullptr;  // ms
    const StatsHistory* cullHistory = nullptr;   // us
    const FrameStageHistories* stageHistory = nullptr;  // ms per stage of the frame

    // Compare
    std::string compareSpec;  // empty: off
    CullStats compareStats;
    bool setsAgree = true;
    const StatsHistory* compareHistory = nullptr;  // us of the second culler

    SceneInfo scene;
    // Moving objects (M, --animate): whether the scene has any, whether they move, the animation's
    // clock and this frame's refit (posing, refitting, the cullers' updates).
    bool canAnimate = false, animating = false;
    double animationSeconds = 0.0, refitMicros = 0.0;

    // Camera
    CameraPose pose;
    bool orbit = false;
    double speed = 0.0, fovDeg = 0.0, nearDist = 0.0, farDist = 0.0;
    bool recording = false, playing = false, paused = false;
    size_t recordedKeys = 0;
    double playTime = 0.0, playDuration = 0.0;
    bool frozen = false, showFrustum = false, showBounds = false, cutaway = false;

    // Overlays
    OverlayMode overlay = OverlayMode::Off;
    bool help = false, vsync = false;
    std::string status;  // last notice (screenshot written, path saved, an error)
    std::string loadingFile;    // a scene being opened in the background; empty: none
    double loadingSeconds = 0.0;
    std::string loadError;      // a recent failed open ("FILE: reason"); empty: none
    std::vector<KeyBindingInfo> bindings;

    // Where the panels record the screen rectangles of the side bar and the plots while they
    // draw (the viewer's scene viewport and the layout dump use them); null: not recorded.
    UiLayout* layout = nullptr;
};

}  // namespace vfc
