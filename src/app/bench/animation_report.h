#pragma once
// The --animate report: report.md (per scene and path, each culler and refit's µs per frame for
// the refit of the leaves and of their ancestors, the culler's update and the cull, the total against the first variant in the same
// rounds, and the visible leaves and triangles its volumes let through) and results.csv.

#include "app/bench/animation_bench.h"
#include "app/bench/bench_report.h"

#include <optional>
#include <string>
#include <vector>

namespace vfc {

// One variant's figures in one cell: medians over rounds of the per-frame times, the spread of the
// total, and per-frame counters.
struct AnimatedFigures {
    double leafMicros = 0, ancestorMicros = 0, updateMicros = 0, cullMicros = 0;
    double totalMicros = 0, totalMin = 0, totalMax = 0;
    double versusFirst = 0;  // the first variant's total / this one's, median of same-round ratios
    double visibleLeaves = 0, visibleTriangles = 0, nodesVisited = 0;
};
[[nodiscard]] AnimatedFigures animatedFigures(const AnimatedCell& cell, size_t variant);

[[nodiscard]] std::optional<std::string> writeAnimationReport(const std::string& dir, const BenchContext& ctx,
                                                              const std::vector<AnimatedCell>& cells);

}  // namespace vfc
