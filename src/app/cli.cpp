#include "app/cli.h"

#include "app/headless_capture.h"
#include "app/headless_options.h"
#include "app/subcommands.h"
#include "app/viewer/viewer_app.h"
#include "app/viewer/viewer_options.h"
#include "cull/registry.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#ifndef VFC_VERSION
#define VFC_VERSION "0.0.0"
#endif

namespace vfc {
namespace {

constexpr const char* kUsage = R"(vfcview - walkthrough viewer and view-frustum culling laboratory

Usage:
  vfcview [SCENE] [--culler NAME[:OPTIONS]]     open SCENE (default: the built-in factory)
  vfcview --list-cullers                        one culler per line: name, then description
  vfcview --list-culler-configs                 every valid --culler spec, one per line
  vfcview --help | --version

SCENE is a .gltf/.glb path or a built-in scene name.
Culler options (vfc-* cullers): pc (plane coherency), oct (octant test), mask (masking),
tr (TR coherency), np (precomputed n/p indices, vfc-aabb only), or all / none,
e.g. --culler vfc-aabb:pc,oct,np

Exit codes: 0 ok, 1 a check failed, 2 bad input or usage.
)";

int usageError(const std::string& message) {
    std::fprintf(stderr, "vfcview: %s (try --help)\n", message.c_str());
    return 2;
}

}  // namespace

int runCli(int argc, char** argv) {
    const std::vector<std::string_view> args(argv + 1, argv + argc);
    if (!args.empty()) {
        for (const Subcommand& sub : subcommands())
            if (args[0] == sub.name) return sub.run(std::span<const std::string_view>(args).subspan(1));
    }
    const auto has = [&](std::string_view flag) { return std::find(args.begin(), args.end(), flag) != args.end(); };
    if (has("--headless") && !has("--help") && !has("-h")) return runHeadlessCommand(args);
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string_view a = args[i];
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            std::fputs("\n", stdout);
            std::fputs(std::string(viewerUsage()).c_str(), stdout);
            std::fputs("\n", stdout);
            std::fputs(std::string(headlessUsage()).c_str(), stdout);
            if (!subcommands().empty()) std::fputs("\nSubcommands (vfcview NAME --help for each):\n", stdout);
            for (const Subcommand& sub : subcommands())
                std::printf("  %-16s %s\n", std::string(sub.name).c_str(), std::string(sub.summary).c_str());
            return 0;
        }
        if (a == "--version") {
            std::printf("vfcview %s\n", VFC_VERSION);
            return 0;
        }
        if (a == "--list-cullers") {
            std::fputs(describeCullers().c_str(), stdout);
            return 0;
        }
        if (a == "--list-culler-configs") {
            for (const std::string& spec : allCullerConfigs()) std::puts(spec.c_str());
            return 0;
        }
    }
    // Everything else is the viewer's: its options are checked before looking for a display.
    std::string error;
    const auto viewer = parseViewerOptions(args, error);
    if (!viewer) return usageError(error);
    const char* display = std::getenv("DISPLAY");
    const bool noDisplay = display == nullptr || *display == '\0';
    if (noDisplay && args.empty()) return runDefaultHeadless();
    if (noDisplay) {
        std::fprintf(stderr, "vfcview: no display (DISPLAY is not set); use --headless\n");
        return 2;
    }
    return runViewer(*viewer);
}

}  // namespace vfc
