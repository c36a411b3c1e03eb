#include "ui/panels.h"

#include "ui/history_plot.h"
#include "ui/plot_colours.h"

#include <imgui.h>

#include <array>
#include <cinttypes>

namespace vfc {
namespace {

constexpr float kFrameBudgetsMs[] = {16.7f, 33.3f};  // 60 and 30 fps

void row(const char* name, uint64_t v) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(name);
    ImGui::TableNextColumn();
    ImGui::Text("%" PRIu64, v);
}

// Where the frame goes: the CPU stages stacked (they add up to the frame time), GPU time as a
// line over them where timer queries measure it.
void drawStagePlot(const UiModel& m) {
    const FrameStageHistories& h = *m.stageHistory;
    std::array<PlotSeries, kFrameStageCount> layers;
    for (size_t i = 0; i < kFrameStageCount; ++i) layers[i] = {kFrameStageNames[i], &h.stage[i], kStageRgb[i]};
    const bool gpu = m.gpuTimerAvailable && h.gpu.size() > 0;
    const PlotSeries gpuLine{"gpu", &h.gpu, kGpuRgb};
    ImGui::TextUnformatted("frame stages, stacked (legend: mean ms)");
    stackedPlot(m, "frame_stages", layers, kFrameRgb, gpu ? std::span(&gpuLine, 1) : std::span<const PlotSeries>{},
                "ms", 64.0f, kFrameBudgetsMs);
    ImGui::BeginGroup();
    plotLegend(layers);
    ImGui::EndGroup();
    if (ImGui::IsItemHovered()) {
        ImGui::BeginTooltip();
        for (const PlotSeries& l : layers) plotSummary(l, "ms");
        ImGui::EndTooltip();
    }
    if (gpu)
        plotSummary(gpuLine, "ms");
    else
        ImGui::TextDisabled("gpu: unavailable (software GL)");
}

}  // namespace

void drawStatsPanel(const UiModel& m, CommandQueue&) {
    const CullStats& s = m.stats;
    if (m.frameHistory) {
        const PlotSeries frame{"frame", m.frameHistory, kFrameRgb};
        plotSummary(frame, "ms");
        linePlot(m, "frame_ms", std::span(&frame, 1), "ms", 56.0f, kFrameBudgetsMs);
    }
    if (m.cullHistory) {
        const PlotSeries cull{"cull", m.cullHistory, kCullRgb};
        plotSummary(cull, "us");
        linePlot(m, "cull_us", std::span(&cull, 1), "us", 44.0f);
    }
    if (m.stageHistory) drawStagePlot(m);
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
}

}  // namespace vfc
