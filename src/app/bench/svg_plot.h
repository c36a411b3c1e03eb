#pragma once
// Minimal SVG charts for the benchmark report (no plotting dependency): grouped bars and lines.

#include <string>
#include <vector>

namespace vfc {

struct ChartSeries {
    std::string name;
    std::vector<double> values;
};

// Grouped bar chart: one group per category, one bar per series. A dashed line marks y = 1.
[[nodiscard]] std::string svgBarChart(const std::string& title, const std::vector<std::string>& categories,
                                      const std::vector<ChartSeries>& series, const std::string& yLabel);
// Line chart over x = 0, 1, 2, ...
[[nodiscard]] std::string svgLineChart(const std::string& title, const std::vector<ChartSeries>& series,
                                       const std::string& xLabel, const std::string& yLabel);

// Log-log line chart of each series over `xs` (decade grid on both axes); values <= 0 are left out.
// Series past the seventh colour are drawn dashed, past the fourteenth dotted.
[[nodiscard]] std::string svgLogLogChart(const std::string& title, const std::vector<double>& xs,
                                         const std::vector<ChartSeries>& series, const std::string& xLabel,
                                         const std::string& yLabel);

}  // namespace vfc
