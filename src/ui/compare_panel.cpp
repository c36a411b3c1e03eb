#include "ui/panels.h"

#include "cull/registry.h"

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
        const double a = m.stats.cullMicros, b = m.compareStats.cullMicros;
        ImGui::Text("%s: %.1f us", m.cullerSpec.c_str(), a);
        ImGui::Text("%s: %.1f us", m.compareSpec.c_str(), b);
        // Speedup of the main culler over the second one on this very frame.
        if (a > 0.0) ImGui::Text("speedup %.2fx", b / a);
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
