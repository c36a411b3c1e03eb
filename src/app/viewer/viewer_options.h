#pragma once
// The options of the interactive viewer, `vfcview [SCENE] ...` with a display. Parsed and checked
// before a window opens, so a bad input fails at once with one line.

#include "gl/depth_seed.h"
#include "draw/submit_mode.h"
#include "vfc/scene/scene.h"

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace vfc {

// The default culler of the viewer: the paper's AABB test with the optimizations that never
// change the visible set (the octant test on boxes and TR coherency may).
inline constexpr std::string_view kDefaultViewerCuller = "vfc-aabb:pc,mask,np";

struct ViewerOptions {
    std::string scene;  // empty: the built-in default
    std::string culler{kDefaultViewerCuller};
    std::string occlusion = "none";  // the occlusion stage behind the culler (occluder_registry.h)
    HierarchyKind hierarchy = HierarchyKind::Authored;
    SubmitMode submit = SubmitMode::Auto;  // docs/drawing.md
    int width = 1280, height = 720;
    std::optional<int> frames;  // exit after this many frames
    std::string screenshot;     // written after the last frame (needs --frames)
    std::string script;         // command script, see viewer_script.h
    std::string cameraPath;     // played from the start (and looped)
    bool stepPath = false;      // the path advances one keyframe per frame, not in real time
    bool animate = false;       // start with the scene's objects moving (M toggles)
    DepthSeedMode depthSeed = DepthSeedMode::Auto;  // frames start from the occluder's depth (gl/depth_seed.h)
    std::string timings;        // CSV, one row per frame, written at exit
    bool vsync = true;
    bool hidden = false;        // an invisible window (tests on a real display)
};

// Parses the arguments after the program name. Null with a one-line `error` on bad usage.
[[nodiscard]] std::optional<ViewerOptions> parseViewerOptions(std::span<const std::string_view> args,
                                                              std::string& error);

// The help text of the viewer options, for --help.
[[nodiscard]] std::string_view viewerUsage();

}  // namespace vfc
