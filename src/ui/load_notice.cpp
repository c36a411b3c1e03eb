#include "ui/panels.h"

#include <imgui.h>

#include <algorithm>

namespace vfc {

void drawLoadNotice(const UiModel& m) {
    if (m.loadingFile.empty() && m.loadError.empty()) return;
    // Bottom centre of the window, over the scene, whether or not the panels are shown: opening
    // a file by dropping it must be answered where the user looks.
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const float width = std::min(420.0f, vp->WorkSize.x - 20.0f);
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + 0.5f * vp->WorkSize.x, vp->WorkPos.y + vp->WorkSize.y - 10.0f),
                            ImGuiCond_Always, ImVec2(0.5f, 1.0f));
    // Sized here rather than fitted: a fitted window stays hidden in its first frame, and the
    // notice must show in the frame the open starts.
    const ImGuiStyle& style = ImGui::GetStyle();
    const float textWidth = width - 2.0f * style.WindowPadding.x;
    float height = 2.0f * style.WindowPadding.y;
    if (!m.loadingFile.empty()) height += ImGui::GetTextLineHeightWithSpacing() + ImGui::GetFrameHeightWithSpacing();
    if (!m.loadError.empty()) height += ImGui::CalcTextSize(m.loadError.c_str(), nullptr, false, textWidth).y;
    ImGui::SetNextWindowSize(ImVec2(width, height), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.85f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_NoNav;
    if (ImGui::Begin("##load-notice", nullptr, flags)) {
        if (!m.loadingFile.empty()) drawLoadProgress(m);
        if (!m.loadError.empty()) drawLoadError(m);
    }
    ImGui::End();
}

}  // namespace vfc
