#pragma once
// History plots that fill the panel's width, on a scale that follows the recent data (a nice
// number with headroom, see plot_scale.h) with the scale written in the plot's corner. Each plot
// records its rectangle and curve colour in the model's layout (for the screenshot tests).

#include "ui/stats_history.h"
#include "ui/ui_model.h"

#include <cstdint>
#include <span>

namespace vfc {

struct PlotSeries {
    const char* name;  // in the legend and summary lines
    const StatsHistory* history;
    uint32_t rgb;  // 0xRRGGBB
};

// "NAME 12.3 UNIT  mean 11.9  p95 14.0" with a colour swatch: the recent window in numbers.
void plotSummary(const PlotSeries& s, const char* unit);

// Lines of one or more histories on a shared scale (the last, drawn on top, is the one the layout
// names), with horizontal budget lines where they fit the scale. `id` names the plot in the layout
// ("plot.ID") and keeps its scale from frame to frame.
void linePlot(const UiModel& m, const char* id, std::span<const PlotSeries> lines, const char* unit, float height,
              std::span<const float> budgets = {});

// Histories stacked as filled areas, bottom first, with their sum outlined in `outlineRgb`, and
// optional lines on top (e.g. GPU time, which overlaps the stacked CPU stages).
void stackedPlot(const UiModel& m, const char* id, std::span<const PlotSeries> layers, uint32_t outlineRgb,
                 std::span<const PlotSeries> lines, const char* unit, float height,
                 std::span<const float> budgets = {});

// One colour swatch, name and mean per series, wrapping to the panel width.
void plotLegend(std::span<const PlotSeries> series);

}  // namespace vfc
