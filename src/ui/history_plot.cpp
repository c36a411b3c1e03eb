#include "ui/history_plot.h"

#include "ui/flow_layout.h"
#include "ui/layout_recorder.h"
#include "ui/plot_scale.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace vfc {
namespace {

constexpr float kCurveThickness = 2.0f;
constexpr ImU32 kBudgetColour = IM_COL32(235, 60, 60, 200);

ImU32 colourOf(uint32_t rgb, int alpha = 255) {
    return IM_COL32((rgb >> 16) & 0xff, (rgb >> 8) & 0xff, rgb & 0xff, alpha);
}

// A plot's rectangle on screen and its value-to-pixel mapping.
struct PlotArea {
    ImVec2 lo, hi;
    double scale = 1.0;
    ImDrawList* draw = nullptr;

    // Sample i of n: the oldest at the left edge, the newest at the right one.
    [[nodiscard]] float x(size_t i, size_t n) const {
        return n < 2 ? hi.x : lo.x + (hi.x - lo.x) * static_cast<float>(i) / static_cast<float>(n - 1);
    }
    [[nodiscard]] float y(double v) const {
        const double f = std::clamp(v / scale, 0.0, 1.0);
        return hi.y - (hi.y - lo.y) * static_cast<float>(f);
    }
};

// Reserves the full panel width, draws the frame and the budget lines that fit, and records the
// rectangle. The scale is kept per plot in ImGui's window storage: it is the plot's own state.
PlotArea beginPlot(const UiModel& m, const char* id, double peak, float height, std::span<const float> budgets,
                   uint32_t curveRgb) {
    ImGuiStorage* storage = ImGui::GetStateStorage();
    const ImGuiID key = ImGui::GetID(id);
    const double scale = nextPlotScale(storage->GetFloat(key, 0.0f), peak);
    storage->SetFloat(key, static_cast<float>(scale));

    ImGui::Dummy(ImVec2(std::max(1.0f, ImGui::GetContentRegionAvail().x), height));
    PlotArea a{ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), scale, ImGui::GetWindowDrawList()};
    a.draw->AddRectFilled(a.lo, a.hi, ImGui::GetColorU32(ImGuiCol_FrameBg));
    for (float b : budgets)
        if (b <= scale) a.draw->AddLine(ImVec2(a.lo.x, a.y(b)), ImVec2(a.hi.x, a.y(b)), kBudgetColour);
    recordLayoutRect(m, std::string("plot.") + id, a.lo, a.hi, curveRgb);
    return a;
}

// The scale in the top left corner, over the curves.
void endPlot(const PlotArea& a, const char* unit) {
    char label[32];
    std::snprintf(label, sizeof label, "%g %s", a.scale, unit);
    a.draw->AddText(ImVec2(a.lo.x + 3.0f, a.lo.y + 1.0f), ImGui::GetColorU32(ImGuiCol_TextDisabled), label);
}

void drawLine(const PlotArea& a, const std::vector<float>& values, size_t n, uint32_t rgb) {
    if (values.size() < 2) return;
    const size_t offset = n - values.size();  // shorter histories end at the right edge too
    std::vector<ImVec2> points;
    points.reserve(values.size());
    for (size_t i = 0; i < values.size(); ++i) points.emplace_back(a.x(offset + i, n), a.y(values[i]));
    a.draw->AddPolyline(points.data(), static_cast<int>(points.size()), colourOf(rgb), 0, kCurveThickness);
}

double peakOf(std::span<const PlotSeries> series) {
    double out = 0.0;
    for (const PlotSeries& s : series) out = std::max(out, plotPeak(s.history->ordered()));
    return out;
}

size_t longest(std::span<const PlotSeries> series) {
    size_t n = 0;
    for (const PlotSeries& s : series) n = std::max(n, s.history->size());
    return n;
}

void swatch(uint32_t rgb) {
    const float line = ImGui::GetTextLineHeight(), side = line * 0.75f;
    const ImVec2 p = ImGui::GetCursorScreenPos();
    ImGui::Dummy(ImVec2(side, line));
    const float top = p.y + (line - side) * 0.5f;
    ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(p.x, top), ImVec2(p.x + side, top + side), colourOf(rgb));
    ImGui::SameLine();
}

}  // namespace

void plotSummary(const PlotSeries& s, const char* unit) {
    swatch(s.rgb);
    const StatsHistory& h = *s.history;
    // Wrapped: a culler spec as the name can be longer than the side bar is wide.
    ImGui::TextWrapped("%s %.3g %s  mean %.3g  p95 %.3g", s.name, h.latest(), unit, h.mean(), h.p95());
}

void linePlot(const UiModel& m, const char* id, std::span<const PlotSeries> lines, const char* unit, float height,
              std::span<const float> budgets) {
    if (lines.empty()) return;
    // The layout names the last curve: drawn on top, it is the one a screenshot shows everywhere.
    const PlotArea a = beginPlot(m, id, peakOf(lines), height, budgets, lines.back().rgb);
    const size_t n = longest(lines);
    for (const PlotSeries& s : lines) drawLine(a, s.history->ordered(), n, s.rgb);
    endPlot(a, unit);
}

void stackedPlot(const UiModel& m, const char* id, std::span<const PlotSeries> layers, uint32_t outlineRgb,
                 std::span<const PlotSeries> lines, const char* unit, float height, std::span<const float> budgets) {
    if (layers.empty()) return;
    size_t n = layers.front().history->size();
    for (const PlotSeries& s : layers) n = std::min(n, s.history->size());
    // Cumulative tops per layer, over the newest n samples every layer has.
    std::vector<std::vector<float>> tops;
    std::vector<float> sum(n, 0.0f);
    for (const PlotSeries& s : layers) {
        const auto v = s.history->ordered();
        for (size_t i = 0; i < n; ++i) sum[i] += v[v.size() - n + i];
        tops.push_back(sum);
    }
    const PlotArea a = beginPlot(m, id, std::max(plotPeak(sum), peakOf(lines)), height, budgets, outlineRgb);
    // Plain fills: anti-aliased edges would leave seams between neighbouring quads.
    const ImDrawListFlags saved = a.draw->Flags;
    a.draw->Flags &= ~ImDrawListFlags_AntiAliasedFill;
    for (size_t l = 0; l < layers.size(); ++l) {
        const ImU32 c = colourOf(layers[l].rgb, 220);
        for (size_t i = 0; i + 1 < n; ++i) {
            const float base0 = l ? tops[l - 1][i] : 0.0f, base1 = l ? tops[l - 1][i + 1] : 0.0f;
            const float x0 = a.x(i, n), x1 = a.x(i + 1, n);
            a.draw->AddQuadFilled(ImVec2(x0, a.y(base0)), ImVec2(x0, a.y(tops[l][i])), ImVec2(x1, a.y(tops[l][i + 1])),
                                  ImVec2(x1, a.y(base1)), c);
        }
    }
    a.draw->Flags = saved;
    drawLine(a, sum, n, outlineRgb);
    const size_t lineCount = std::max(n, longest(lines));
    for (const PlotSeries& s : lines) drawLine(a, s.history->ordered(), lineCount, s.rgb);
    endPlot(a, unit);
}

void plotLegend(std::span<const PlotSeries> series) {
    const float swatchWidth = ImGui::GetTextLineHeight() * 0.75f + ImGui::GetStyle().ItemSpacing.x;
    for (size_t i = 0; i < series.size(); ++i) {
        char label[64];
        std::snprintf(label, sizeof label, "%s %.3g", series[i].name, series[i].history->mean());
        if (i > 0) sameLineIfFits(swatchWidth + ImGui::CalcTextSize(label).x);
        swatch(series[i].rgb);
        ImGui::TextUnformatted(label);
    }
}

}  // namespace vfc
