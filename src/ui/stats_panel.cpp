#include "ui/panels.h"

#include "ui/history_plot.h"
#include "ui/plot_colours.h"
#include "vfc/cull/vfc_options.h"

#include <imgui.h>

#include <array>
#include <cinttypes>
#include <string>
#include <string_view>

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

// The draw calls, labelled with the submission; the draws the GPU executes beside them where they
// differ (indirect and gpu: one call, many commands; docs/drawing.md).
void drawCallsRow(const UiModel& m) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::Text("draw calls, %s", m.submitMode.c_str());
    ImGui::TableNextColumn();
    if (m.drawCommands == m.drawCalls)
        ImGui::Text("%" PRIu64, m.drawCalls);
    else
        ImGui::Text("%" PRIu64 " (%" PRIu64 " commands)", m.drawCalls, m.drawCommands);
}

void msRow(const char* name, double ms) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(name);
    ImGui::TableNextColumn();
    ImGui::Text("%.3f", ms);
}

// A --timings column's name as a row label: "occ_nodes_tested" is "nodes tested" (one name per
// counter everywhere, and no second list to keep in step with occlusion_stats.h).
std::string occlusionLabel(std::string_view column) {
    std::string label(column.substr(column.find('_') + 1));
    for (char& c : label)
        if (c == '_') c = ' ';
    return label;
}

// The occlusion stage's counters and times of this frame (occlusion_stats.h), when one runs.
void drawOcclusionTable(const UiModel& m) {
    const OcclusionStats& o = m.occlusion;
    if (m.occlusionSpec == "none") {
        // Its counters are all zero: one line instead of a table of them.
        ImGui::TextDisabled("occlusion: none (O or the Culling panel turns it on)");
        return;
    }
    ImGui::Text("occlusion: %s", m.occlusionSpec.c_str());
    if (!ImGui::BeginTable("occlusion", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) return;
    for (const OcclusionCounterColumn& c : kOcclusionCounterColumns) row(occlusionLabel(c.name).c_str(), o.*c.field);
    for (const OcclusionTimeColumn& c : kOcclusionTimeColumns) msRow(occlusionLabel(c.name).c_str(), o.*c.field);
    ImGui::EndTable();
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
        row("leaves drawn", m.leavesDrawn);
        drawCallsRow(m);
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
        // Section 5's counters only with their option on: otherwise they stay zero.
        if (m.options & kNearFarPair) row("paired planes", s.pairedPlanes);
        if (m.options & kViewCone) row("cone rejects", s.coneRejects);
        ImGui::EndTable();
    }
    drawOcclusionTable(m);
}

}  // namespace vfc
