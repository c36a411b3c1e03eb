#pragma once
// The outputs of `vfcview bench --frames-rendered`: report.md (a table per scene and path, the
// issue's targets), frames.csv (every round, frame and combination, in the capture's --timings
// column names), results.json, and an SVG plot of frame time per frame per scene and path.

#include <optional>
#include <string>
#include <vector>

#include "app/bench/bench_report.h"
#include "app/bench/frame_bench_runner.h"

namespace vfc {

struct FrameBenchContext {
    BenchContext machine;  // cpu, build, revision, date, frames, repeats, quick
    std::string glRenderer, glVersion, backend, hierarchy;
    int width = 0, height = 0;
    bool spread = false;  // frames sampled over the whole path (--spread), not its first keyframes
    bool depthSeed = true;  // the frames' depth started from the occluder's (gl/depth_seed.h)
    double wallSeconds = 0.0;
};

// Writes every output into `dir` (created if needed). Returns an error line on failure.
[[nodiscard]] std::optional<std::string> writeFrameBenchReport(
    const std::string& dir, const FrameBenchContext& ctx, const std::vector<FrameBenchCell>& cells);

}  // namespace vfc
