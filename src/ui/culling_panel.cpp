#include "ui/panels.h"

#include "cull/registry.h"
#include "cull/vfc_options.h"

#include <imgui.h>

#include <string>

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
    for (const VfcOptionInfo& o : kVfcOptionInfo) {
        if (!(m.allowedOptions & o.bit)) continue;
        bool on = (m.options & o.bit) != 0;
        const std::string label = std::string(o.key) + "  " + std::string(o.description);
        if (ImGui::Checkbox(label.c_str(), &on)) out.push_back(cmd::Option{std::string(o.key), on});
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
    ImGui::TextDisabled("spec: %s", m.cullerSpec.c_str());
    ImGui::PopID();
}

}  // namespace vfc
