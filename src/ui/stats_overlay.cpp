#include "ui/panels.h"

#include <imgui.h>

namespace vfc {

void drawStatsOverlay(const UiModel& m) {
    if (m.overlay == OverlayMode::Off) return;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x - 10.0f, vp->WorkPos.y + 10.0f), ImGuiCond_Always,
                            ImVec2(1.0f, 0.0f));
    ImGui::SetNextWindowBgAlpha(0.6f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoInputs;
    if (ImGui::Begin("##stats overlay", nullptr, flags)) {
        // Frame time first, in ms: an fps number alone hides what a budget is spent on.
        const double mean = m.frameHistory ? m.frameHistory->mean() : m.frameMs;
        ImGui::Text("%.2f ms  (%.1f fps, mean %.2f ms)", m.frameMs, mean > 0 ? 1000.0 / mean : 0.0, mean);
        if (m.overlay == OverlayMode::Timings) {
            ImGui::Text("cull %.1f us   occlusion %.2f ms   submit %.2f ms", m.stats.cullMicros, m.occlusion.cpuMs,
                        m.submitMs);
            if (m.gpuTimerAvailable && m.gpuMs)
                ImGui::Text("gpu %.2f ms", *m.gpuMs);
            else
                ImGui::TextUnformatted("gpu unavailable (software GL)");
            if (m.frameHistory) ImGui::Text("p95 frame %.2f ms", m.frameHistory->p95());
        }
        if (m.overlay == OverlayMode::Counts) {
            ImGui::Text("leaves %llu (drawn %llu)  triangles %llu", static_cast<unsigned long long>(m.stats.visibleLeaves),
                        static_cast<unsigned long long>(m.leavesDrawn),
                        static_cast<unsigned long long>(m.stats.visibleTriangles));
            ImGui::Text("draw calls %llu (%s, %llu commands)  nodes visited %llu",
                        static_cast<unsigned long long>(m.drawCalls), m.submitMode.c_str(),
                        static_cast<unsigned long long>(m.drawCommands),
                        static_cast<unsigned long long>(m.stats.nodesVisited));
            ImGui::Text("scene: %llu triangles, %zu draw items", static_cast<unsigned long long>(m.scene.triangles),
                        m.scene.drawItems);
        }
        ImGui::Text("%s%s", m.cullerSpec.c_str(), m.frozen ? "  [culling camera frozen]" : "");
    }
    ImGui::End();
}

}  // namespace vfc
