#include "ui/panels.h"

#include "vfc/cull/registry.h"
#include "vfc/cull/vfc_options.h"
#include "ui/flow_layout.h"

#include <imgui.h>

#include <string>
#include <utility>

namespace vfc {
namespace {

// The BV kind line: the paper's cullers (one registry entry per kind) switch kind with radio
// buttons; every other culler's kind is fixed.
void drawVolumeKind(const std::string& cullerName, CommandQueue& out) {
    ImGui::TextUnformatted("BV kind:");
    const CullerInfo* current = findCuller(cullerName);
    if (current && !current->paperFamily) {
        ImGui::SameLine();
        ImGui::TextDisabled("%s (fixed by the culler)", std::string(volumeKindName(current->volume)).c_str());
        return;
    }
    for (const CullerInfo& c : cullerRegistry()) {
        if (!c.paperFamily) continue;
        const std::string kind(volumeKindName(c.volume));
        // Five kinds do not fit one line of a narrow side bar: they flow onto the next.
        sameLineIfFits(ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(kind.c_str()).x);
        if (ImGui::RadioButton(kind.c_str(), c.name == cullerName)) out.push_back(cmd::BvKind{kind});
    }
}

// Checkbox labels that fit a narrow side bar; the full description is the tooltip.
std::string shortOptionName(std::string_view key) {
    constexpr std::pair<std::string_view, std::string_view> kShort[] = {
        {"pc", "plane coherency"}, {"oct", "octant"},           {"mask", "masking"},
        {"tr", "TR coherency"},    {"np", "n/p precomputed"}, {"nf", "near/far pair"},
        {"ic", "straddle cache"},  {"io", "index order"},      {"cone", "view cone"}};
    for (const auto& [k, name] : kShort)
        if (k == key) return std::string(name);
    return "";
}

}  // namespace

void drawCullingPanel(const UiModel& m, CommandQueue& out) {
    ImGui::PushID("culling");
    if (ImGui::BeginCombo("culler", m.cullerName.c_str())) {
        for (const CullerInfo& c : cullerRegistry()) {
            const std::string name(c.name);
            if (ImGui::Selectable(name.c_str(), name == m.cullerName)) {
                // Keep the options the new culler also accepts.
                out.push_back(cmd::Culler{formatCullerSpec(name, m.options & c.options)});
            }
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(c.description).c_str());
        }
        ImGui::EndCombo();
    }

    drawVolumeKind(m.cullerName, out);

    if (m.allowedOptions == 0) ImGui::TextDisabled("no optimizations for this culler");
    bool first = true;
    for (const VfcOptionInfo& o : kVfcOptionInfo) {
        if (!(m.allowedOptions & o.bit)) continue;
        bool on = (m.options & o.bit) != 0;
        const std::string label = std::string(o.key) + " " + shortOptionName(o.key);
        if (!first) sameLineIfFits(ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x +
                                   ImGui::CalcTextSize(label.c_str()).x);
        first = false;
        if (ImGui::Checkbox(label.c_str(), &on)) out.push_back(cmd::Option{std::string(o.key), on});
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("%s: %s", std::string(o.key).c_str(), std::string(o.description).c_str());
    }

    ImGui::TextUnformatted("hierarchy:");
    ImGui::SameLine();
    if (ImGui::RadioButton("authored", m.hierarchy == HierarchyKind::Authored))
        out.push_back(cmd::Hierarchy{HierarchyKind::Authored});
    ImGui::SameLine();
    const bool hasRebuilt = m.scene.rebuilt.nodes > 0;
    if (!hasRebuilt) ImGui::BeginDisabled();
    if (ImGui::RadioButton("rebuilt", m.hierarchy == HierarchyKind::Rebuilt))
        out.push_back(cmd::Hierarchy{HierarchyKind::Rebuilt});
    if (!hasRebuilt) ImGui::EndDisabled();
    ImGui::PushTextWrapPos(0.0f);  // a long spec wraps instead of running under the edge
    ImGui::TextDisabled("spec: %s", m.cullerSpec.c_str());
    ImGui::PopTextWrapPos();

    // The second stage: what the occluder removes of the culler's leaves (never a pixel).
    if (ImGui::BeginCombo("occlusion", m.occlusionSpec.c_str())) {
        for (const OccluderChoice& c : m.occluders) {
            if (ImGui::Selectable(c.spec.c_str(), c.spec == m.occlusionSpec)) out.push_back(cmd::Occlusion{c.spec});
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", c.description.c_str());
        }
        ImGui::EndCombo();
    }
    // How the renderer submits what is left (docs/drawing.md): the same pixels either way.
    ImGui::TextUnformatted("submit:");
    for (const char* mode : {"per-leaf", "indirect", "gpu"}) {
        ImGui::SameLine();
        if (ImGui::RadioButton(mode, m.submitMode == mode) && m.submitMode != mode) out.push_back(cmd::Submit{mode});
    }
    ImGui::PopID();
}

}  // namespace vfc
