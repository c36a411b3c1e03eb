#include "ui/plot_scale.h"

#include "ui/stats_history.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace vfc {
namespace {

// Finer than 1-2-5: a curve at 40 % of a 1-2-5 scale wastes most of a small plot.
constexpr double kNiceSteps[] = {1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0};

}  // namespace

double plotPeak(std::vector<float> values) {
    if (values.empty()) return 0.0;
    const double max = *std::max_element(values.begin(), values.end());
    return std::min(max, 2.0 * nearestRankQuantile(values, 0.75));
}

double niceCeiling(double v) {
    if (!(v > 0.0) || !std::isfinite(v)) return 1.0;
    const double decade = std::pow(10.0, std::floor(std::log10(v)));
    for (double step : kNiceSteps) {
        // A relative epsilon: 20.0 stays 20, not 30, after log10/pow rounding.
        if (v <= step * decade * (1.0 + 1e-9)) return step * decade;
    }
    return 10.0 * decade;
}

double nextPlotScale(double current, double peak) {
    const double wanted = niceCeiling(peak * kPlotHeadroom);
    if (!(current > 0.0) || wanted > current) return wanted;
    if (niceCeiling(peak * kPlotHeadroom * 1.5) < current) return wanted;
    return current;
}

}  // namespace vfc
