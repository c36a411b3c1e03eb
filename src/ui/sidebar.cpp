#include "ui/panels.h"

#include "ui/layout_recorder.h"

#include <imgui.h>

#include <algorithm>

namespace vfc {

void drawSidebar(const UiModel& m, CommandQueue& out) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    // A column on the left, as tall as the window; the user drags its right edge. The scene is
    // drawn in the rest of the window (the viewer reads the width back from the layout).
    const float maxWidth = vp->WorkSize.x * kSidebarMaxFraction;
    const float minWidth = std::min(kSidebarMinWidth, maxWidth);
    ImGui::SetNextWindowPos(vp->WorkPos, ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(kSidebarDefaultWidth, vp->WorkSize.y), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSizeConstraints(ImVec2(minWidth, vp->WorkSize.y), ImVec2(maxWidth, vp->WorkSize.y));
    ImGui::SetNextWindowBgAlpha(0.85f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                   ImGuiWindowFlags_NoSavedSettings;
    if (ImGui::Begin("vfcview", nullptr, flags)) {
        if (ImGui::CollapsingHeader("Culling", ImGuiTreeNodeFlags_DefaultOpen)) drawCullingPanel(m, out);
        if (ImGui::CollapsingHeader("Stats", ImGuiTreeNodeFlags_DefaultOpen)) drawStatsPanel(m, out);
        if (ImGui::CollapsingHeader("Compare", ImGuiTreeNodeFlags_DefaultOpen)) drawComparePanel(m, out);
        if (ImGui::CollapsingHeader("Scene")) drawScenePanel(m, out);
        if (ImGui::CollapsingHeader("Camera")) drawCameraPanel(m, out);
        if (!m.status.empty()) ImGui::TextWrapped("%s", m.status.c_str());
    }
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    recordLayoutRect(m, "sidebar", pos, ImVec2(pos.x + size.x, pos.y + size.y));
    ImGui::End();
}

}  // namespace vfc
