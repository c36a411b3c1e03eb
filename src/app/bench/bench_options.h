#pragma once
// Command line of `vfcview bench`.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vfc {

struct BenchOptions {
    std::vector<std::string> scenes{"factory", "cell", "shopfloor"};
    std::vector<std::string> navigation{"general", "random", "rotation", "translation"};
    int frames = 600;
    int repeats = 15;
    std::string cameraPath;  // benchmark this path instead of the generated ones
    std::string output = "out/bench";
    uint64_t seed = 1;
    bool quick = false;
    bool help = false;
};

inline constexpr const char* kBenchUsage = R"(Usage: vfcview bench [options]
Reproduces the paper's Tables 1-9: culls fixed-step camera paths through the built-in scenes with
every row's culler and its baseline, interleaved over repeats, and writes report.md, results.csv,
results.json and SVG plots.

  --scenes LIST       built-in scenes or .gltf/.glb files (default factory,cell,shopfloor)
  --nav LIST          general,random,rotation,translation (default: all four)
  --frames N          frames per path (default 600)
  --repeats R         timed rounds per variant (default 15)
  --camera-path FILE  benchmark this path (CSV or OSG .path) instead of generated ones
  --seed K            seed of the generated paths (default 1)
  --output DIR        where the report goes (default out/bench)
  --quick             60 frames, 3 rounds: checks the pipeline, not the speed
)";

// Parses the arguments after "bench"; returns an error line on bad input.
[[nodiscard]] std::optional<std::string> parseBenchOptions(std::span<const std::string_view> args, BenchOptions& out);

}  // namespace vfc
