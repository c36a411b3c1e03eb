#include "ui/layout_recorder.h"

#include <cmath>

namespace vfc {

void recordLayoutRect(const UiModel& m, std::string name, ImVec2 min, ImVec2 max, std::optional<uint32_t> curveRgb) {
    if (!m.layout) return;
    const ImGuiIO& io = ImGui::GetIO();
    const ImVec2 s = io.DisplayFramebufferScale;
    // Pixels the rectangle covers: ImGui rectangles are half-open, so round both edges the same way.
    auto px = [](float v) { return static_cast<int>(std::lround(v)); };
    const int x0 = px(min.x * s.x), y0 = px(min.y * s.y), x1 = px(max.x * s.x), y1 = px(max.y * s.y);
    m.layout->add({std::move(name), x0, y0, x1 - x0, y1 - y0, curveRgb});
}

}  // namespace vfc
