#include "ui/panels.h"

#include <imgui.h>

namespace vfc {

void drawScenePanel(const UiModel& m, CommandQueue&) {
    const SceneInfo& s = m.scene;
    ImGui::Text("%s  (%s)", s.name.c_str(), s.source.c_str());
    ImGui::Text("draw items %zu, materials %zu, textures %zu", s.drawItems, s.materials, s.textures);
    ImGui::Text("triangles %llu, vertices %zu", static_cast<unsigned long long>(s.triangles), s.vertices);
    ImGui::Text("authored: %u nodes, %u leaves, depth %u", s.authored.nodes, s.authored.leaves, s.authored.maxDepth);
    if (s.rebuilt.nodes)
        ImGui::Text("rebuilt:  %u nodes, %u leaves, depth %u", s.rebuilt.nodes, s.rebuilt.leaves, s.rebuilt.maxDepth);
    else
        ImGui::TextDisabled("rebuilt: none (the authored tree is used)");
}

}  // namespace vfc
