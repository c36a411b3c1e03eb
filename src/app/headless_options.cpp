#include "app/headless_options.h"

#include "cull/registry.h"

#include <charconv>
#include <cmath>

namespace vfc {
namespace {

template <typename T>
bool parseNumber(std::string_view s, T& out) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return !s.empty() && ec == std::errc() && end == s.data() + s.size();
}

}  // namespace

std::string_view headlessUsage() {
    return R"(Headless capture (no window, no display needed):
  vfcview SCENE --headless [--backend auto|osmesa|egl] [--camera-path FILE]
          [--culler NAME[:OPTIONS]]... [--hierarchy authored|rebuilt]
          [--output 'dir/{frame:05}.png'] [--timings run.csv] [--summary run.json]
          [--dump-visible vis.csv] [--resolution WxH] [--frames N] [--warmup N]
          [--reference DIR [--reference-threshold T] [--reference-tolerance C]]
          [--frame-timeout SECONDS] [--hud] [--quiet]
  --backend        auto (default): EGL on a GPU, else OSMesa, else EGL's software platform
  --camera-path    CSV (t,px,py,pz,qx,qy,qz,qw[,fov_y]) or OSG .path; sampled at --frames
                   evenly spaced times (default: one frame per keyframe). Without a path the
                   scene's first viewpoint is rendered --frames times (default 1).
  --culler         may be repeated: every frame is culled and rendered with each culler
  --output         frame file template: {frame}, {frame:05}, {culler}
  --timings        CSV, one row per frame and culler: pose, cull/draw/frame times, counters
  --summary        JSON: GL context, resolution, projection, hashes, per-culler statistics
  --dump-visible   CSV, per frame and culler: the node ids of the visible leaves
  --reference      compare each frame with DIR/<its file name>; exit 1 on a mismatch and
                   write <frame>.diff.png next to the frame. A pixel differs when a channel
                   differs by more than --reference-tolerance (default 2); a frame mismatches
                   when more than --reference-threshold (default 0) of its pixels differ.
  --warmup         frames rendered (from the first pose) before timing (default 2)
  --frame-timeout  a frame that takes longer is an error, exit 2 (default 60)
  --hud            draw the stats overlay (times, counters, culler) into the captured frames;
                   without it frames show the scene only
)";
}

std::optional<HeadlessOptions> parseHeadlessOptions(std::span<const std::string_view> args, std::string& error) {
    HeadlessOptions o;
    bool cullerGiven = false;
    auto fail = [&](std::string why) -> std::optional<HeadlessOptions> {
        error = std::move(why);
        return std::nullopt;
    };
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string_view a = args[i];
        auto value = [&](std::string_view& v) {
            if (i + 1 >= args.size()) return false;
            v = args[++i];
            return true;
        };
        std::string_view v;
        if (a == "--headless") continue;
        if (a == "--quiet") {
            o.quiet = true;
            continue;
        }
        if (!a.starts_with("-")) {
            if (!o.scene.empty()) return fail("more than one scene given ('" + o.scene + "', '" + std::string(a) + "')");
            o.scene = a;
            continue;
        }
        if (a == "--hud") {
            o.hud = true;
            continue;
        }
        if (!value(v)) return fail(std::string(a) + " needs a value");
        if (a == "--backend") {
            const auto b = parseHeadlessBackend(v);
            if (!b) return fail("unknown backend '" + std::string(v) + "' (use auto, osmesa or egl)");
            o.backend = *b;
        } else if (a == "--camera-path") {
            o.cameraPath = v;
        } else if (a == "--culler") {
            std::string why;
            if (!createCuller(v, why)) return fail(why);
            if (!cullerGiven) o.cullers.clear();
            cullerGiven = true;
            o.cullers.emplace_back(v);
        } else if (a == "--hierarchy") {
            if (v != "authored" && v != "rebuilt") return fail("--hierarchy must be authored or rebuilt");
            o.hierarchy = v == "rebuilt" ? HierarchyKind::Rebuilt : HierarchyKind::Authored;
        } else if (a == "--output") {
            o.output = v;
        } else if (a == "--timings") {
            o.timings = v;
        } else if (a == "--summary") {
            o.summary = v;
        } else if (a == "--dump-visible") {
            o.dumpVisible = v;
        } else if (a == "--resolution") {
            if (!parseResolution(v, o.width, o.height))
                return fail("bad resolution '" + std::string(v) + "' (expected WxH, each 1..16384, e.g. 1280x720)");
        } else if (a == "--frames") {
            int n = 0;
            if (!parseNumber(v, n) || n < 1) return fail("--frames must be a positive integer, not '" + std::string(v) + "'");
            o.frames = n;
        } else if (a == "--warmup") {
            if (!parseNumber(v, o.warmup) || o.warmup < 0)
                return fail("--warmup must be a non-negative integer, not '" + std::string(v) + "'");
        } else if (a == "--reference") {
            o.reference = v;
        } else if (a == "--reference-threshold") {
            if (!parseNumber(v, o.referenceThreshold) || !(o.referenceThreshold >= 0 && o.referenceThreshold <= 1))
                return fail("--reference-threshold must be a fraction in [0, 1], not '" + std::string(v) + "'");
        } else if (a == "--reference-tolerance") {
            if (!parseNumber(v, o.referenceTolerance) || o.referenceTolerance < 0 || o.referenceTolerance > 255)
                return fail("--reference-tolerance must be an integer in [0, 255], not '" + std::string(v) + "'");
        } else if (a == "--frame-timeout") {
            if (!parseNumber(v, o.frameTimeoutSeconds) || !(o.frameTimeoutSeconds > 0) ||
                !std::isfinite(o.frameTimeoutSeconds))
                return fail("--frame-timeout must be a positive number of seconds, not '" + std::string(v) + "'");
        } else {
            return fail("unknown option '" + std::string(a) + "' for --headless");
        }
    }
    if (!o.reference.empty() && o.output.empty()) return fail("--reference needs --output (the frames to compare)");
    return o;
}

}  // namespace vfc
