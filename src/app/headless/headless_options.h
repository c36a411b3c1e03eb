#pragma once
// The options of `vfcview SCENE --headless ...` (docs/headless.md), parsed and checked
// before anything is rendered, so that a bad input fails at once with one line.

#include "gl/depth_seed.h"
#include "app/common/resolution.h"
#include "draw/submit_mode.h"
#include "gl/gl_context.h"
#include "vfc/scene/scene.h"

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vfc {

struct HeadlessOptions {
    std::string scene;  // name or path; empty: the built-in default
    HeadlessBackend backend = HeadlessBackend::Auto;
    std::string cameraPath;              // empty: the scene's first viewpoint
    std::vector<std::string> cullers{"none"};  // specs, each frame is rendered with every one
    std::vector<std::string> occluders{"none"};  // occlusion stages, each behind every culler
    HierarchyKind hierarchy = HierarchyKind::Authored;
    SubmitMode submit = SubmitMode::Auto;  // how the visible set is drawn (docs/drawing.md)
    std::string output;                  // template, see output_template.h
    std::string timings, summary, dumpVisible;
    int width = 1280, height = 720;
    std::optional<int> frames;           // default: the path's keyframe count, or 1
    int warmup = 2;
    std::string reference;               // folder of baseline images
    double referenceThreshold = 0.0;     // fraction of pixels allowed to differ
    int referenceTolerance = 2;          // per channel, 0..255
    double frameTimeoutSeconds = 60.0;   // watchdog
    bool quiet = false;                  // no progress lines
    bool hud = false;                    // draw the stats overlay into the frames
    bool animate = false;                // the scene's objects move (SceneMotion) at each frame's time
    DepthSeedMode depthSeed = DepthSeedMode::Auto;  // frames start from the occluder's depth (gl/depth_seed.h)
};

// Parses the arguments (the whole command line after the program name, `--headless` included).
// Null with a one-line `error` on bad usage.
[[nodiscard]] std::optional<HeadlessOptions> parseHeadlessOptions(std::span<const std::string_view> args,
                                                                  std::string& error);

// The help text of the headless options, for --help.
[[nodiscard]] std::string_view headlessUsage();

}  // namespace vfc
