#pragma once
// Command line of `vfcview bench`.

#include "vfc/scene/scene.h"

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
    bool framesGiven = false;  // --frames on the command line (a given path is then resampled)
    // With a camera path the frusta are the capture's: this hierarchy, this aspect, the scene's
    // default viewpoint's fov and near/far.
    HierarchyKind hierarchy = HierarchyKind::Rebuilt;
    int width = 1280, height = 720;
    bool frameCounters = false;  // write frame_counters.csv (every frame's counters)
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
  --camera-path FILE  benchmark this path (CSV or OSG .path) instead of the generated ones: one
                      frame per keyframe (resampled to N frames when --frames is given), culled
                      as a headless capture of --resolution with --hierarchy renders it
  --hierarchy H       with --camera-path: authored or rebuilt (default rebuilt)
  --resolution WxH    with --camera-path: the aspect of the frusta (default 1280x720)
  --frame-counters    also write frame_counters.csv: each variant's counters frame by frame, with
                      the same column names as the --timings files of the capture and viewer
  --seed K            seed of the generated paths (default 1)
  --output DIR        where the report goes (default out/bench)
  --quick             60 frames (of generated paths), 3 rounds: checks the pipeline, not the speed
)";

// Parses the arguments after "bench"; returns an error line on bad input.
[[nodiscard]] std::optional<std::string> parseBenchOptions(std::span<const std::string_view> args, BenchOptions& out);

}  // namespace vfc
