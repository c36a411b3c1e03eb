#pragma once
// The benchmark's outputs: report.md (the paper's tables beside ours, the counters that explain
// them, the targets), results.csv, results.json, and SVG plots.

#include "app/bench/bench_runner.h"

#include <optional>
#include <string>
#include <vector>

namespace vfc {

struct BenchContext {
    std::string cpu, compiler, buildType, flags, gitRevision, date, pinning, projection;
    int cores = 0, frames = 0, repeats = 0;
    uint64_t seed = 0;
    bool quick = false;
    bool frameCounters = false;  // also write frame_counters.csv
};

// One number as `printfFormat` (a single double conversion) writes it.
[[nodiscard]] std::string formatNumber(double v, const char* printfFormat = "%.2f");
// The report's first lines: CPU, build and revision, as Markdown list items.
[[nodiscard]] std::string machineLines(const BenchContext& ctx);
// Writes each (file name, bytes) into `dir` (created if needed). Returns an error line on failure.
[[nodiscard]] std::optional<std::string> writeReportFiles(
    const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files);

// Writes every output into `dir` (created if needed). Returns an error line on failure.
[[nodiscard]] std::optional<std::string> writeBenchReport(const std::string& dir, const BenchContext& context,
                                                          const std::vector<BenchCell>& cells);

}  // namespace vfc
