#include "app/headless/headless_options.h"

#include "app/cli/option_values.h"
#include "app/common/atomic_file.h"
#include "occlusion/occluder_registry.h"

#include <algorithm>

namespace vfc {

std::string_view headlessUsage() {
    return R"(Headless capture (no window, no display needed):
  vfcview SCENE --headless [--backend auto|osmesa|egl] [--camera-path FILE]
          [--culler NAME[:OPTIONS]]... [--occlusion NAME[:OPTION]]...
          [--hierarchy authored|rebuilt] [--submit auto|indirect|per-leaf|gpu]
          [--output 'dir/{frame:05}.png'] [--timings run.csv] [--summary run.json]
          [--dump-visible vis.csv] [--resolution WxH] [--frames N] [--warmup N]
          [--reference DIR [--reference-threshold T] [--reference-tolerance C]]
          [--frame-timeout SECONDS] [--animate] [--[no-]depth-seed] [--hud] [--quiet]
  --backend        auto (default): EGL on a GPU, else OSMesa, else EGL's software platform
  --camera-path    CSV (t,px,py,pz,qx,qy,qz,qw[,fov_y]) or OSG .path; sampled at --frames
                   evenly spaced times (default: one frame per keyframe). Without a path the
                   scene's first viewpoint is rendered --frames times (default 1).
  --culler         the frustum culler (default none: every leaf drawn); may be repeated: every
                   frame is culled and rendered with each culler
  --occlusion      the occlusion stage behind the culler (--list-occluders; default none); may
                   be repeated: every frame is rendered with each culler and each occluder
  --hierarchy      the culling hierarchy: the scene's own nodes (authored, default) or rebuilt
                   (the BVH a glTF file gets; a built-in scene has none)
  --submit         how the visible set is drawn: indirect (a few multi-draw-indirect calls,
                   GL 4.3), per-leaf (a draw call per draw item), gpu (compute passes cull the
                   culler's leaves against the frustum and write the draws; with --culler none
                   no CPU traversal) or auto (default: indirect on a hardware context and scene
                   that allow it, per-leaf on software GL, never gpu); the same pixels every way
  --output         frame file template: {frame}, {frame:05}, {culler}, {occlusion}
  --timings        CSV, one row per frame, culler and occluder: pose, times, counters
  --summary        JSON: GL context, resolution, projection, hashes, per-culler statistics
  --dump-visible   CSV, per frame and culler: the node ids of the leaves drawn (after occlusion)
  --reference      compare each frame with DIR/<its file name>; exit 1 on a mismatch and
                   write <frame>.diff.png next to the frame. A pixel differs when a channel
                   differs by more than --reference-tolerance (default 2); a frame mismatches
                   when more than --reference-threshold (default 0) of its pixels differ.
  --warmup         frames rendered (from the first pose) before timing (default 2)
  --frame-timeout  a frame that takes longer is an error, exit 2 (default 60, at most 1e6)
  --animate        the scene's robots, forklifts and conveyor loads move (built-in factory, cell,
                   shopfloor): each frame is posed at its path time (without a path, frame k at
                   k/30 s) and every culler and occluder sees the refit hierarchy
  --depth-seed     start each frame's depth from the depth the occluder drew, a margin behind,
                   so hidden fragments are not shaded (the same pixels); --no-depth-seed: at the
                   far plane. Default: seeded on a hardware GPU, not on software GL, where it
                   costs about what it saves
  --hud            draw the stats overlay (times, counters, culler) into the captured frames;
                   without it frames show the scene only
  --quiet          no progress lines on stderr (errors and warnings still go there)
)";
}

std::optional<HeadlessOptions> parseHeadlessOptions(std::span<const std::string_view> args,
                                                    std::string& error) {
    HeadlessOptions o;
    bool cullerGiven = false, occluderGiven = false;
    cli::CommandParser p;  // --help is the top level's (cli.cpp)
    p.positional("SCENE", o.scene);
    p.flag("--headless", [] {});
    p.flag("--quiet", o.quiet);
    p.flag("--hud", o.hud);
    p.flag("--animate", o.animate);
    p.flagPair("--depth-seed", "--no-depth-seed",
               [&](bool on) { o.depthSeed = on ? DepthSeedMode::On : DepthSeedMode::Off; });
    p.option("--backend",
             [&](std::string_view option, const std::string& v) -> std::optional<std::string> {
                 const auto b = parseHeadlessBackend(v);
                 if (!b) return cli::badValue(option, "auto, osmesa or egl", v);
                 o.backend = *b;
                 return std::nullopt;
             });
    p.option("--camera-path", o.cameraPath);
    // Repeatable: every frame is rendered with each culler given (the first replaces the default).
    p.repeatableOption("--culler", [&](std::string_view option, const std::string& v) -> std::optional<std::string> {
        if (auto e = cli::cullerSpecError(v)) return e;
        if (!cullerGiven) o.cullers.clear();
        cullerGiven = true;
        // Twice the same culler would write two runs under one name (the summary keeps one).
        if (std::find(o.cullers.begin(), o.cullers.end(), v) != o.cullers.end())
            return std::string(option) + " " + v + " is given twice";
        o.cullers.push_back(v);
        return std::nullopt;
    });
    p.repeatableOption("--occlusion", [&](std::string_view option, const std::string& v) -> std::optional<std::string> {
        if (auto e = occluderSpecError(v)) return e;
        if (!occluderGiven) o.occluders.clear();
        occluderGiven = true;
        if (std::find(o.occluders.begin(), o.occluders.end(), v) != o.occluders.end())
            return std::string(option) + " " + v + " is given twice";
        o.occluders.push_back(v);
        return std::nullopt;
    });
    p.option("--hierarchy", cli::hierarchyKind(o.hierarchy));
    p.option("--submit", cli::submitMode(o.submit));
    p.option("--output", o.output);
    p.option("--timings", o.timings);
    p.option("--summary", o.summary);
    p.option("--dump-visible", o.dumpVisible);
    p.option("--resolution", cli::resolution(o.width, o.height));
    p.option("--frames", cli::wholeNumber(o.frames, 1));
    p.option("--warmup", cli::wholeNumber(o.warmup, 0));
    p.option("--reference", o.reference);
    bool comparisonGiven = false;
    const cli::Setter threshold = cli::realNumber(o.referenceThreshold, "a fraction in [0, 1]",
                                                  [](double t) { return t >= 0 && t <= 1; });
    p.option("--reference-threshold", [&](std::string_view option, const std::string& v) {
        comparisonGiven = true;
        return threshold(option, v);
    });
    const cli::Setter tolerance = cli::wholeNumber(o.referenceTolerance, 0, 255);
    p.option("--reference-tolerance", [&](std::string_view option, const std::string& v) {
        comparisonGiven = true;
        return tolerance(option, v);
    });
    p.option("--frame-timeout",
             // At most 1e6 s (11 days): the deadline is a steady_clock time point, which a longer
             // span would overflow.
             cli::realNumber(o.frameTimeoutSeconds, "a positive number of seconds, at most 1e6",
                             [](double t) { return t > 0 && t <= 1e6; }));
    p.otherModes({"--no-vsync", "--step-path", "--hidden"}, {"--screenshot", "--script"},
                 "is the viewer's (the capture has no window; leave out --headless)");
    const cli::ParseResult r = p.parse(args);
    if (r.error) {
        error = *r.error;
        return std::nullopt;
    }
    if (comparisonGiven && o.reference.empty()) {
        error = "--reference-threshold and --reference-tolerance need --reference (the frames to compare with)";
        return std::nullopt;
    }
    if (!o.output.empty() && !cli::endsWithIgnoringCase(o.output, ".png") && !writtenInPlace(o.output)) {
        error = "--output " + o.output + ": frames are written as PNG; the name must end in .png";
        return std::nullopt;
    }
    if (!o.reference.empty() && o.output.empty()) {
        error = "--reference needs --output (the frames to compare)";
        return std::nullopt;
    }
    return o;
}

}  // namespace vfc
