#include "ui/panels.h"

#include "vfc/cull/registry.h"
#include "ui/history_plot.h"
#include "ui/plot_colours.h"

#include <imgui.h>

#include <string>

namespace vfc {

void drawComparePanel(const UiModel& m, CommandQueue& out) {
    ImGui::PushID("compare");
    const char* current = m.compareSpec.empty() ? "off" : m.compareSpec.c_str();
    if (ImGui::BeginCombo("second culler", current)) {
        if (ImGui::Selectable("off", m.compareSpec.empty())) out.push_back(cmd::Compare{""});
        for (const CullerInfo& c : cullerRegistry()) {
            const std::string name(c.name);
            if (ImGui::Selectable(name.c_str(), name == m.compareSpec)) out.push_back(cmd::Compare{name});
        }
        ImGui::EndCombo();
    }
    if (!m.compareSpec.empty()) {
        if (m.cullHistory && m.compareHistory) {
            // The same window and scale for both, so the curves compare at a glance.
            const PlotSeries both[] = {{m.cullerSpec.c_str(), m.cullHistory, kCullRgb},
                                       {m.compareSpec.c_str(), m.compareHistory, kCompareRgb}};
            for (const PlotSeries& s : both) plotSummary(s, "us");
            linePlot(m, "compare_cull_us", both, "us", 44.0f);
            // Speedup of the main culler over the second one, on the mean of the recent window:
            // one frame's ratio jumps with every scheduling hiccup.
            const double a = m.cullHistory->mean(), b = m.compareHistory->mean();
            if (a > 0.0) ImGui::Text("speedup %.2fx (mean)", b / a);
        }
        if (m.setsAgree)
            ImGui::TextColored(ImVec4(0.4f, 1.0f, 0.4f, 1.0f), "visible sets agree (%llu leaves)",
                               static_cast<unsigned long long>(m.stats.visibleLeaves));
        else
            ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.3f, 1.0f), "visible sets differ: %llu vs %llu leaves",
                               static_cast<unsigned long long>(m.stats.visibleLeaves),
                               static_cast<unsigned long long>(m.compareStats.visibleLeaves));
    }
    ImGui::PopID();
}

}  // namespace vfc
