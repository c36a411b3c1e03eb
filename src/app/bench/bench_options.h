#pragma once
// Command line of `vfcview bench`.

#include "gl/depth_seed.h"
#include "vfc/scene/scene.h"

#include "draw/submit_mode.h"
#include "scene/builtin_scenes.h"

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
    // With a camera path the frusta are the capture's: this hierarchy (the capture's default),
    // this aspect, the scene's default viewpoint's fov and near/far. The generated paths cull
    // each scene's rebuilt hierarchy where it has one (a glTF file), else its authored one.
    HierarchyKind hierarchy = HierarchyKind::Authored;
    int width = 1280, height = 720;
    bool frameCounters = false;  // write frame_counters.csv (every frame's counters)
    std::string output = "out/bench";
    uint64_t seed = 1;
    bool quick = false;
    bool help = false;
    // --frames-rendered: headless rendered frames per frustum culler x occluder (frame_bench_runner.h),
    // along the committed paths in `pathsDir` unless --camera-path gives one.
    bool framesRendered = false;
    std::vector<std::string> cullers{"simd-aabb"};
    std::vector<std::string> occluders{"none", "hiz", "chc++", "chc++:owners"};
    // Submissions compared (docs/drawing.md): each combination is drawn with each. One by default,
    // as the capture's: two double the run.
    std::vector<SubmitMode> submits{SubmitMode::Auto};
    std::string pathsDir = "scenes/paths";
    bool spread = false;  // sample the whole path evenly instead of taking its first keyframes
    DepthSeedMode depthSeed = DepthSeedMode::Auto;  // frames start from the occluder's depth (gl/depth_seed.h)
    // --scaling: generated scenes of these sizes (leaves) and families along one fixed walk
    // (scaling_bench.h); `cullers` then defaults to defaultScalingSpecs().
    bool scaling = false;
    std::vector<uint64_t> sizes{1'000, 10'000, 100'000, 1'000'000, 10'000'000};
    std::vector<ScalingFamily> families{ScalingFamily::City, ScalingFamily::RandomBoxes};
    // --animate: the scenes' objects move, every culler refits and culls (animation_bench.h);
    // `cullers` then defaults to defaultAnimationSpecs().
    bool animate = false;
};

// --animate's defaults, where they differ from the culling bench's.
inline constexpr int kAnimationRepeats = 5;

// --scaling's defaults, where they differ from the culling bench's.
inline constexpr int kScalingFrames = 120;
inline constexpr int kScalingRepeats = 5;
inline constexpr int kScalingQuickFrames = 20;

// --frames-rendered's defaults, where they differ from the culling bench's. 40 frames keep the
// default run (12 built-in paths and the city street, 3 rounds, 1280x720) under ten minutes on
// the project's 2-core llvmpipe VM, where a city frame without occlusion takes about a second.
inline constexpr int kFrameBenchFrames = 40;
inline constexpr int kFrameBenchRepeats = 3;
inline constexpr int kFrameBenchQuickFrames = 4;
// Frames at the start of each round that the per-frame statistics leave out (frame_bench_report.cpp).
inline constexpr size_t kFrameBenchSettlingFrames = 2;

inline constexpr const char* kBenchUsage = R"(Usage: vfcview bench [options]
Reproduces the paper's Tables 1-9: culls fixed-step camera paths through the built-in scenes with
every row's culler and its baseline, interleaved over repeats, and writes report.md, results.csv,
results.json and SVG plots.

  --scenes LIST       built-in scenes or .gltf/.glb files (default factory,cell,shopfloor);
                      every file is read before the first scene is measured
  --nav LIST          general,random,rotation,translation (default: all four)
  --frames N          frames per path (default 600)
  --repeats R         timed rounds per variant (default 15)
  --camera-path FILE  benchmark this path (CSV or OSG .path) instead of the generated ones: one
                      frame per keyframe (resampled to N frames when --frames is given), culled
                      as a headless capture of --resolution with --hierarchy renders it
  --hierarchy H       with --camera-path: authored or rebuilt (default authored, as the capture)
  --resolution WxH    with --camera-path: the aspect of the frusta (default 1280x720)
  --frame-counters    also write frame_counters.csv: each variant's counters frame by frame, with
                      the same column names as the --timings files of the capture and viewer
  --seed K            seed of the generated paths (default 1)
  --output DIR        where the report goes (default out/bench)
  --quick             60 frames (of generated paths), 3 rounds: checks the pipeline, not the speed

Rendered frames (--frames-rendered): headless end-to-end frame time (cull + occlusion + draw +
glFinish) per frustum culler x occluder, on an OSMesa/EGL context, with the item-id oracle's count
of truly visible leaves per frame; writes report.md, frames.csv, results.json and SVG plots.
  --frames-rendered   switch to this mode
  --cullers LIST      frustum cullers (default simd-aabb)
  --occlusion LIST    occluders, see --list-occluders (default none,hiz,chc++,chc++:owners)
  --submit LIST       submissions (auto, indirect, per-leaf, gpu), each culler x occluder drawn
                      with each (default auto, as the capture's --submit); per-leaf,indirect,gpu
                      compares them in the same rounds
  --scenes LIST       default factory,cell,shopfloor,city: the built-in scenes along their committed
                      paths (PATHS/SCENE-NAV.csv for each --nav kind), the city along
                      PATHS/city-street.csv only (whatever --nav says); --camera-path replaces them
  --paths DIR         where the committed paths are (default scenes/paths)
  --frames N          frames per path: its first N keyframes, at the path's own 30 Hz step, as a
                      walk plays in the viewer (default 40: the default run stays under ten
                      minutes on a 2-core software-GL machine)
  --spread            sample the N frames evenly over the whole path instead (as a capture with
                      --frames does): frames far apart, so an occluder's last frame is a poorer guess
  --repeats R         interleaved rounds (default 3); --resolution WxH (default 1280x720)
  --hierarchy H       authored or rebuilt (default authored, as the viewer and the capture)
  --depth-seed, --no-depth-seed
                      start each frame's depth from the occluder's depth, or at the far plane
                      (default: as the capture, seeded on a hardware GPU only)
  --quick             4 frames, 1 round: checks the pipeline, not the speed
  --output DIR        where the report goes (default out/frames)

Scaling study (--scaling): generated scenes from a thousand to ten million leaves, one fixed walk
(1 km along x through the centre, far plane 2 km), every culler interleaved; per size and culler
the µs per frame, ns per visited node, bytes per node and bind time, who wins at which size;
writes report.md, results.csv, results.json and log-log SVG plots.
  --scaling           switch to this mode
  --sizes LIST        leaf counts, whole numbers or powers of ten as 1e6 (default 1e3,1e4,1e5,1e6,1e7;
                      at most 1e7); the city grows in whole blocks of 50 leaves
  --families LIST     city (the built-in city's blocks, districts of 8 x 8) and boxes (random boxes
                      under a binary Morton hierarchy) (default city,boxes)
  --cullers LIST      culler specs (default: every culler, vfc-* with pc,oct,mask,tr); above 4 million
                      nodes they are bound six at a time (memory), each group with simd-aabb
  --frames N          frames of the walk (default 120); --repeats R interleaved rounds (default 5)
  --output DIR        where the report goes (default out/scaling)
  --quick             sizes 1e3,1e4 (unless --sizes), 20 frames, 1 round: checks the pipeline

Moving objects (--animate): the paper's section 5 conjecture on OBBs for moving objects. The
scenes' robots, forklifts and conveyor loads move; every frame the volumes each culler reads are
refit (AABBs from the vertices and from the local box, OBBs and spheres transformed), the culler
is told which nodes moved, and the view is culled; per culler and refit the µs per frame of the
refit, the update and the cull, and the visible leaves and triangles; writes report.md, results.csv.
  --animate           switch to this mode
  --scenes LIST       built-in scenes with moving parts (default factory,cell,shopfloor)
  --nav LIST          the generated paths, as above (default: all four); --frames N (default 600)
  --cullers LIST      culler specs (default vfc-aabb:pc,oct,mask,tr,vfc-obb:pc,oct,mask,tr,simd-aabb,
                      frontier-aabb)
  --repeats R         interleaved rounds (default 5); --output DIR (default out/animation)
  --quick             60 frames, 1 round: checks the pipeline
)";

// Parses the arguments after "bench"; returns an error line on bad input.
[[nodiscard]] std::optional<std::string> parseBenchOptions(std::span<const std::string_view> args, BenchOptions& out);

}  // namespace vfc
