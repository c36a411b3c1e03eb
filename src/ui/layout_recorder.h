#pragma once
// Records an ImGui screen rectangle into the model's UiLayout (when the viewer asked for one),
// converted to framebuffer pixels.

#include "ui/ui_model.h"

#include <imgui.h>

namespace vfc {

void recordLayoutRect(const UiModel& m, std::string name, ImVec2 min, ImVec2 max,
                      std::optional<uint32_t> curveRgb = std::nullopt);

}  // namespace vfc
