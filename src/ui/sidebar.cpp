#include "ui/panels.h"

#include <imgui.h>

namespace vfc {

void drawSidebar(const UiModel& m, CommandQueue& out) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    // A fixed column on the left: predictable in screenshots, never covering the middle.
    const float width = 320.0f;
    ImGui::SetNextWindowPos(vp->WorkPos, ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(width, vp->WorkSize.y), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.85f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                   ImGuiWindowFlags_NoSavedSettings;
    if (ImGui::Begin("vfcview", nullptr, flags)) {
        if (ImGui::CollapsingHeader("Culling", ImGuiTreeNodeFlags_DefaultOpen)) drawCullingPanel(m, out);
        if (ImGui::CollapsingHeader("Stats", ImGuiTreeNodeFlags_DefaultOpen)) drawStatsPanel(m, out);
        if (ImGui::CollapsingHeader("Compare", ImGuiTreeNodeFlags_DefaultOpen)) drawComparePanel(m, out);
        if (ImGui::CollapsingHeader("Scene")) drawScenePanel(m, out);
        if (ImGui::CollapsingHeader("Camera")) drawCameraPanel(m, out);
        if (!m.status.empty()) ImGui::TextWrapped("%s", m.status.c_str());
    }
    ImGui::End();
}

}  // namespace vfc
