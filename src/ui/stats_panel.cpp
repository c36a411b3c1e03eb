#include "ui/panels.h"

#include "ui/plot_with_budgets.h"

#include <imgui.h>

#include <cinttypes>

namespace vfc {
namespace {

constexpr float kFrameScaleMs = 50.0f;   // fixed: 16.7 and 33.3 ms budget lines fit below it
constexpr float kCullScaleUs = 500.0f;

void row(const char* name, uint64_t v) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(name);
    ImGui::TableNextColumn();
    ImGui::Text("%" PRIu64, v);
}

}  // namespace

void drawStatsPanel(const UiModel& m, CommandQueue&) {
    const CullStats& s = m.stats;
    ImGui::Text("frame %.2f ms (%.0f fps)  cull %.1f us", m.frameMs, m.frameMs > 0 ? 1000.0 / m.frameMs : 0.0,
                s.cullMicros);
    if (m.gpuTimerAvailable && m.gpuMs)
        ImGui::Text("submit %.2f ms  gpu %.2f ms", m.submitMs, *m.gpuMs);
    else
        ImGui::Text("submit %.2f ms  gpu: unavailable (software GL)", m.submitMs);
    if (ImGui::BeginTable("counters", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
        row("visible leaves", s.visibleLeaves);
        row("visible triangles", s.visibleTriangles);
        row("draw calls", m.drawCalls);
        row("triangles drawn", m.trianglesDrawn);
        row("nodes visited", s.nodesVisited);
        row("plane tests", s.planeTests);
        row("outside", s.outside);
        row("inside", s.inside);
        row("intersecting", s.intersecting);
        row("coherency hits", s.coherencyHits);
        row("octant uses", s.octantUses);
        row("masked planes", s.maskedPlanes);
        row("TR early outs", s.trEarlyOuts);
        row("exact tests", s.exactTests);
        ImGui::EndTable();
    }
    if (m.frameHistory) plotWithBudgets("frame ms", *m.frameHistory, kFrameScaleMs, {16.7f, 33.3f}, "ms");
    if (m.cullHistory) plotWithBudgets("cull us", *m.cullHistory, kCullScaleUs, {}, "us");
}

}  // namespace vfc
