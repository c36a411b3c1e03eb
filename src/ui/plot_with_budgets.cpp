#include "ui/plot_with_budgets.h"

#include <imgui.h>

#include <cstdio>

namespace vfc {

void plotWithBudgets(const char* label, const StatsHistory& h, float scaleMax, std::initializer_list<float> budgets,
                     const char* unit) {
    const auto values = h.ordered();
    char overlay[96];
    std::snprintf(overlay, sizeof overlay, "%.2f %s  mean %.2f  p95 %.2f", h.latest(), unit, h.mean(), h.p95());
    // Padded to the full capacity on the left so the plot scrolls at a constant rate.
    std::vector<float> padded(h.capacity() - values.size(), 0.0f);
    padded.insert(padded.end(), values.begin(), values.end());
    ImGui::PlotLines(label, padded.data(), static_cast<int>(padded.size()), 0, overlay, 0.0f, scaleMax,
                     ImVec2(-1.0f, 56.0f));
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    for (float b : budgets) {
        if (b > scaleMax) continue;
        const float y = hi.y - (hi.y - lo.y) * (b / scaleMax);
        draw->AddLine(ImVec2(lo.x, y), ImVec2(hi.x, y), IM_COL32(255, 160, 60, 170));
    }
}

}  // namespace vfc
