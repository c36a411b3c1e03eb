#include "app/viewer/viewer_options.h"

#include "app/cli/option_values.h"
#include "app/common/atomic_file.h"
#include "app/common/distinct_files.h"
#include "occlusion/occluder_registry.h"

namespace vfc {
namespace {

std::optional<std::string> viewerFileCollision(const ViewerOptions& o) {
    const NamedFile inputs[] = {{"--camera-path", o.cameraPath},
                                {"--script", o.script},
                                {"SCENE", existingFile(o.scene)}};
    const NamedFile outputs[] = {{"--timings", o.timings}, {"--screenshot", o.screenshot}};
    return collidingFiles(inputs, outputs);
}

}  // namespace

std::string_view viewerUsage() {
    return R"(Interactive viewer (needs a display; F1 in the window lists the keys):
  vfcview [SCENE] [--culler NAME[:OPTIONS]] [--occlusion NAME[:OPTION]] [--hierarchy authored|rebuilt]
          [--resolution WxH] [--camera-path FILE [--step-path]] [--frames N [--screenshot FILE.png]]
          [--submit auto|indirect|per-leaf|gpu] [--script FILE] [--timings FILE.csv] [--animate]
          [--[no-]depth-seed] [--no-vsync] [--hidden]
  --culler       the culler at start (default vfc-aabb:pc,mask,np); 1-9 and the Culling panel
                 switch it live
  --occlusion    the occlusion stage behind the culler (--list-occluders; default none); O and
                 the Culling panel switch it live
  --resolution   window size (default 1280x720)
  --submit       how the visible set is drawn: indirect (multi-draw indirect), per-leaf (a draw
                 call per draw item), gpu (compute passes cull the culler's leaves against the
                 frustum and write the draws) or auto (default: indirect on a hardware context
                 that allows it, per-leaf on software GL, never gpu); the Stats panel shows
                 which, with the draw calls; the Culling panel and the script's `submit`
                 switch it live
  --camera-path  a CSV or OSG .path camera path, played (looping) from the start
  --step-path    play it one keyframe per frame instead of in real time: the poses (and culling
                 counters) of a headless capture of the same path, whatever the frame rate
  --frames       exit after N frames; with --screenshot, the last frame (panels included) is
                 written to FILE.png first
  --script       run a command script, one command per line (docs/viewer.md, Script commands);
                 the viewer exits at its end. An error names the line (exit 2). `open FILE`
                 loads another scene as dropping it on the window or the Scene panel does.
  --animate      start with the robots, forklifts and conveyor loads moving (built-in factory,
                 cell, shopfloor; M and the Scene panel toggle it, Space pauses it with
                 playback); while a path plays the objects move with the path's time
  --timings      CSV, one row per frame: culler, occlusion, culling pose, cull us, refit us, frame and
                 submit ms, draw calls and commands, every culling and occlusion counter and the occlusion
                 times (the headless --timings column names)
  --depth-seed   start each frame's depth from the depth the occluder drew (the same pixels,
                 fewer fragments shaded); --no-depth-seed: at the far plane. Default: seeded
                 on a hardware GPU, not on software GL, where it costs about what it saves
  --no-vsync     do not wait for the display's refresh (V toggles it)
  --hidden       do not show the window (rendering and screenshots still work)
)";
}

std::optional<ViewerOptions> parseViewerOptions(std::span<const std::string_view> args,
                                                std::string& error) {
    ViewerOptions o;
    cli::CommandParser p;  // --help is the top level's (cli.cpp)
    p.positional("SCENE", o.scene);
    p.flag("--no-vsync", [&] { o.vsync = false; });
    p.flag("--step-path", o.stepPath);
    p.flag("--animate", o.animate);
    p.flagPair("--depth-seed", "--no-depth-seed",
               [&](bool on) { o.depthSeed = on ? DepthSeedMode::On : DepthSeedMode::Off; });
    p.flag("--hidden", o.hidden);
    p.option("--culler", cli::cullerSpec(o.culler));
    p.option("--occlusion", [&](std::string_view, const std::string& v) -> std::optional<std::string> {
        if (auto e = occluderSpecError(v)) return e;
        o.occlusion = v;
        return std::nullopt;
    });
    p.option("--hierarchy", cli::hierarchyKind(o.hierarchy));
    p.option("--submit", cli::submitMode(o.submit));
    p.option("--resolution", cli::resolution(o.width, o.height));
    p.option("--frames", cli::wholeNumber(o.frames, 1));
    p.option("--screenshot", o.screenshot);
    p.option("--script", o.script);
    p.option("--camera-path", o.cameraPath);
    p.option("--timings", o.timings);
    p.otherModes({"--hud", "--quiet"},
                 {"--backend", "--output", "--summary", "--dump-visible", "--warmup", "--reference",
                  "--reference-threshold", "--reference-tolerance", "--frame-timeout"},
                 "is the headless capture's (add --headless)");
    const cli::ParseResult r = p.parse(args);
    if (r.error)
        error = *r.error;
    else if (!o.screenshot.empty() && !cli::endsWithIgnoringCase(o.screenshot, ".png") && !writtenInPlace(o.screenshot))
        error = "--screenshot " + o.screenshot + ": it is written as PNG; the name must end in .png";
    else if (!o.screenshot.empty() && !o.frames)
        error = "--screenshot needs --frames N (the frame to capture)";
    else if (o.stepPath && o.cameraPath.empty())
        error = "--step-path needs --camera-path FILE";
    else if (auto collision = viewerFileCollision(o))
        error = *collision;
    else
        return o;
    return std::nullopt;
}

}  // namespace vfc
