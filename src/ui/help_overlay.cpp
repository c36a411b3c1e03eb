#include "ui/panels.h"

#include <imgui.h>

namespace vfc {

void drawHelpOverlay(const UiModel& m, CommandQueue& out) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y * 0.5f),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.9f);
    bool open = true;
    const ImGuiWindowFlags flags =
        ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove;
    if (ImGui::Begin("Key bindings (F1)", &open, flags)) {
        if (ImGui::BeginTable("bindings", 2, ImGuiTableFlags_RowBg)) {
            for (const KeyBindingInfo& b : m.bindings) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(b.keys.c_str());
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(b.description.c_str());
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
    if (!open) out.push_back(cmd::Flag{ViewFlag::Help, false});
}

}  // namespace vfc
