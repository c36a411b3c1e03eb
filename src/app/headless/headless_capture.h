#pragma once
// `vfcview SCENE --headless ...`: render a camera path (or the scene's first viewpoint) with
// OSMesa or EGL, write frames, timings, a summary and visible sets, compare with baselines.
// Exit codes: 0 ok, 1 a reference mismatch, 2 bad input or no GL (one line on stderr).

#include "app/headless/headless_options.h"
#include "vfc/scene/scene.h"

#include <span>
#include <string_view>

namespace vfc {

// Parses the command line (everything after the program name) and runs the capture.
int runHeadlessCommand(std::span<const std::string_view> args);

// Runs a capture with parsed options; loads o.scene unless `scene` is given.
int runHeadlessCapture(const HeadlessOptions& o, const Scene* scene = nullptr);

// `vfcview` without arguments and without a display: renders the default built-in scene from its
// first viewpoint to out/vfcview-default.png with OSMesa, and says so.
int runDefaultHeadless();

}  // namespace vfc
