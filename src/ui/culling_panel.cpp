#include "ui/panels.h"

#include "vfc/cull/registry.h"
#include "vfc/cull/vfc_options.h"
#include "ui/flow_layout.h"

#include <imgui.h>

#include <string>
#include <utility>

namespace vfc {
namespace {

// The paper's culler comes in one registry entry per bounding-volume kind.
constexpr const char* kBvKinds[] = {"aabb", "obb", "sphere"};

const char* bvKindOf(std::string_view culler) {
    if (culler.starts_with("vfc-")) return nullptr;  // switchable, shown as radio buttons
    if (culler.find("sphere") != std::string_view::npos) return "sphere";
    if (culler.find("aabb") != std::string_view::npos) return "aabb";
    return "-";
}

// Checkbox labels that fit a narrow side bar; the full description is the tooltip.
std::string shortOptionName(std::string_view key) {
    constexpr std::pair<std::string_view, std::string_view> kShort[] = {
        {"pc", "plane coherency"}, {"oct", "octant"},           {"mask", "masking"},
        {"tr", "TR coherency"},    {"np", "n/p precomputed"}};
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
                const uint32_t keep = m.options & c.options;
                out.push_back(cmd::Culler{keep ? name + ":" + formatVfcOptions(keep) : name});
            }
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(c.description).c_str());
        }
        ImGui::EndCombo();
    }

    ImGui::TextUnformatted("BV kind:");
    if (const char* fixed = bvKindOf(m.cullerName)) {
        ImGui::SameLine();
        ImGui::TextDisabled("%s (fixed by the culler)", fixed);
    } else {
        for (const char* kind : kBvKinds) {
            ImGui::SameLine();
            if (ImGui::RadioButton(kind, m.cullerName == std::string("vfc-") + kind)) out.push_back(cmd::BvKind{kind});
        }
    }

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
    ImGui::PopID();
}

}  // namespace vfc
