#pragma once
// The --scaling report: report.md (per family, tables of µs per frame, ns per visited node,
// memory and build time by size, and who wins at which size with the counters that say why),
// results.csv, results.json and log-log SVG plots.

#include "app/bench/bench_report.h"
#include "app/bench/scaling_bench.h"

#include <optional>
#include <string>
#include <vector>

namespace vfc {

// A culler's figures at one point, derived from its measurements.
struct ScalingFigures {
    double microsPerFrame = 0, microsMin = 0, microsMax = 0;  // median over rounds, spread
    double nodesVisitedPerFrame = 0, visibleLeavesPerFrame = 0;
    double nanosPerVisitedNode = 0;  // 0 when the culler visits no node (none)
    double bytesPerNode = 0;         // the bound culler's own heap, per hierarchy node
    double bindMillis = 0;
};
[[nodiscard]] ScalingFigures scalingFigures(const ScalingPoint& p, const VariantMeasurement& v);

[[nodiscard]] std::optional<std::string> writeScalingReport(const std::string& dir, const BenchContext& ctx,
                                                            const std::vector<ScalingPoint>& points);

}  // namespace vfc
