#include "app/bench/bench_stats.h"

#include <algorithm>

namespace vfc {

Spread spreadOf(const std::vector<double>& v) {
    if (v.empty()) return {};
    return Spread{median(v), *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end())};
}

Spread speedup(const BenchCell& cell, std::string_view baseline, std::string_view variant) {
    const VariantMeasurement* b = cell.find(baseline);
    const VariantMeasurement* v = cell.find(variant);
    if (!b || !v) return {};
    std::vector<double> ratios;
    for (size_t r = 0; r < std::min(b->pathMicros.size(), v->pathMicros.size()); ++r)
        if (v->pathMicros[r] > 0) ratios.push_back(b->pathMicros[r] / v->pathMicros[r]);
    return spreadOf(ratios);
}

Spread microsPerFrame(const BenchCell& cell, std::string_view spec) {
    const VariantMeasurement* v = cell.find(spec);
    if (!v || cell.frames == 0) return {};
    std::vector<double> perFrame;
    for (double t : v->pathMicros) perFrame.push_back(t / cell.frames);
    return spreadOf(perFrame);
}

}  // namespace vfc
