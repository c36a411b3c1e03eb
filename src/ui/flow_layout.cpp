#include "ui/flow_layout.h"

#include <imgui.h>

namespace vfc {

void sameLineIfFits(float itemWidth) {
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    ImGui::SameLine();
    if (ImGui::GetCursorScreenPos().x + itemWidth > right) ImGui::NewLine();
}

}  // namespace vfc
