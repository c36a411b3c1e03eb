#include "ui/panels.h"

#include <imgui.h>

#include <array>
#include <cmath>

namespace vfc {
namespace {

// The path being typed. ImGui's InputText edits a caller-owned buffer that must outlive the
// frame; the panel is the only writer and the viewer has one Scene panel.
std::array<char, 1024> gPathInput{};

}  // namespace

void drawLoadProgress(const UiModel& m) {
    ImGui::Text("loading %s... (%.1f s)", m.loadingFile.c_str(), m.loadingSeconds);
    // The importer reports no fraction done: a bar sweeping once a second says it is alive.
    const float sweep = static_cast<float>(std::fmod(m.loadingSeconds, 1.0));
    ImGui::ProgressBar(sweep, ImVec2(-1.0f, 0.0f), "");
}

void drawLoadError(const UiModel& m) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", m.loadError.c_str());
    ImGui::PopStyleColor();
}

void drawScenePanel(const UiModel& m, CommandQueue& out) {
    const SceneInfo& s = m.scene;
    ImGui::Text("%s  (%s)", s.name.c_str(), s.source.c_str());
    ImGui::Text("draw items %zu, materials %zu, textures %zu", s.drawItems, s.materials, s.textures);
    ImGui::Text("triangles %llu, vertices %zu", static_cast<unsigned long long>(s.triangles), s.vertices);
    ImGui::Text("authored: %u nodes, %u leaves, depth %u", s.authored.nodes, s.authored.leaves, s.authored.maxDepth);
    if (s.rebuilt.nodes)
        ImGui::Text("rebuilt:  %u nodes, %u leaves, depth %u", s.rebuilt.nodes, s.rebuilt.leaves, s.rebuilt.maxDepth);
    else
        ImGui::TextDisabled("rebuilt: none (the authored tree is used)");
    if (m.canAnimate) {
        bool animating = m.animating;
        if (ImGui::Checkbox("move robots, forklifts, conveyors (M)", &animating))
            out.push_back(cmd::Flag{ViewFlag::Animate, animating});
        if (m.animating) ImGui::Text("t = %.1f s, refit %.1f us a frame", m.animationSeconds, m.refitMicros);
    } else {
        ImGui::TextDisabled("nothing in this scene moves");
    }

    // Open another scene: a .gltf/.glb path (or drop the file on the window) or a built-in name.
    const bool loading = !m.loadingFile.empty();
    ImGui::BeginDisabled(loading);
    ImGui::SetNextItemWidth(-60.0f);
    const bool entered = ImGui::InputTextWithHint("##open", "model.glb or a built-in name", gPathInput.data(),
                                                  gPathInput.size(), ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if ((ImGui::Button("Open") || entered) && gPathInput[0] != '\0') out.push_back(cmd::Open{gPathInput.data()});
    ImGui::EndDisabled();
    if (loading) drawLoadProgress(m);
    if (!m.loadError.empty()) drawLoadError(m);
}

}  // namespace vfc
