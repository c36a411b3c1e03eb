#pragma once
// `vfcview [SCENE] ...` with a display: the interactive walkthrough viewer (GLFW window, ImGui
// panels). Exit codes: 0 ok, 2 bad input, no window, or a failing script line (one line on
// stderr naming the file and line).

#include "app/viewer/viewer_options.h"

#include <span>
#include <string_view>

namespace vfc {

int runViewer(const ViewerOptions& o);

}  // namespace vfc
