#include "app/viewer/viewer_options.h"

#include "app/headless_options.h"
#include "cull/registry.h"

#include <algorithm>
#include <charconv>
#include <iterator>

namespace vfc {

std::string_view viewerUsage() {
    return R"(Interactive viewer (needs a display; F1 in the window lists the keys):
  vfcview [SCENE] [--culler NAME[:OPTIONS]] [--hierarchy authored|rebuilt] [--resolution WxH]
          [--camera-path FILE [--step-path]] [--frames N [--screenshot FILE.png]] [--script FILE]
          [--timings FILE.csv] [--no-vsync] [--hidden]
  --culler       the culler at start (default vfc-aabb:pc,mask,np); 1-9 and the Culling panel
                 switch it live
  --resolution   window size (default 1280x720)
  --camera-path  a CSV or OSG .path camera path, played (looping) from the start
  --step-path    play it one keyframe per frame instead of in real time: the poses (and culling
                 counters) of a headless capture of the same path, whatever the frame rate
  --frames       exit after N frames; with --screenshot, the last frame (panels included) is
                 written to FILE.png first
  --script       run a command script, one command per line (docs/viewer.md, Script commands);
                 the viewer exits at its end. An error names the line (exit 2). `open FILE`
                 loads another scene as dropping it on the window or the Scene panel does.
  --timings      CSV, one row per frame: culler, culling pose, cull us, frame and submit ms,
                 draw calls, and every culling counter (the headless --timings column names)
  --no-vsync     do not wait for the display's refresh (V toggles it)
  --hidden       do not show the window (rendering and screenshots still work)
)";
}

std::optional<ViewerOptions> parseViewerOptions(std::span<const std::string_view> args, std::string& error) {
    ViewerOptions o;
    auto fail = [&](std::string why) -> std::optional<ViewerOptions> {
        error = std::move(why);
        return std::nullopt;
    };
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string_view a = args[i];
        if (!a.starts_with("-")) {
            if (!o.scene.empty()) return fail("more than one scene given ('" + o.scene + "', '" + std::string(a) + "')");
            o.scene = a;
            continue;
        }
        if (a == "--no-vsync") {
            o.vsync = false;
            continue;
        }
        if (a == "--step-path") {
            o.stepPath = true;
            continue;
        }
        if (a == "--hidden") {
            o.hidden = true;
            continue;
        }
        constexpr std::string_view kValued[] = {"--culler", "--hierarchy", "--resolution", "--frames",
                                                "--screenshot", "--script", "--camera-path", "--timings"};
        if (std::find(std::begin(kValued), std::end(kValued), a) == std::end(kValued))
            return fail("unknown option '" + std::string(a) + "'");
        if (i + 1 >= args.size()) return fail(std::string(a) + " needs a value");
        const std::string_view v = args[++i];
        if (a == "--culler") {
            std::string why;
            if (!createCuller(v, why)) return fail(why);
            o.culler = v;
        } else if (a == "--hierarchy") {
            if (v != "authored" && v != "rebuilt") return fail("--hierarchy must be authored or rebuilt");
            o.hierarchy = v == "rebuilt" ? HierarchyKind::Rebuilt : HierarchyKind::Authored;
        } else if (a == "--resolution") {
            if (!parseResolution(v, o.width, o.height))
                return fail("bad resolution '" + std::string(v) + "' (expected WxH, each 1..16384, e.g. 1280x720)");
        } else if (a == "--frames") {
            int n = 0;
            const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
            if (ec != std::errc() || end != v.data() + v.size() || n < 1)
                return fail("--frames must be a positive integer, not '" + std::string(v) + "'");
            o.frames = n;
        } else if (a == "--screenshot") {
            o.screenshot = v;
        } else if (a == "--script") {
            o.script = v;
        } else if (a == "--camera-path") {
            o.cameraPath = v;
        } else if (a == "--timings") {
            o.timings = v;
        }
    }
    if (!o.screenshot.empty() && !o.frames) return fail("--screenshot needs --frames N (the frame to capture)");
    if (o.stepPath && o.cameraPath.empty()) return fail("--step-path needs --camera-path FILE");
    return o;
}

}  // namespace vfc
