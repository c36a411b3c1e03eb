#include "app/vfcview/cli.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "app/cli/command_parser.h"
#include "app/common/build_info.h"
#include "app/headless/headless_capture.h"
#include "app/headless/headless_options.h"
#include "app/vfcview/memory_limit.h"
#include "app/vfcview/subcommands.h"
#include "app/viewer/key_map.h"
#include "app/viewer/viewer_app.h"
#include "app/viewer/viewer_options.h"
#include "occlusion/occluder_registry.h"
#include "vfc/cull/registry.h"
#include "scene/builtin_scenes.h"

namespace vfc {
namespace {

constexpr const char* kIntro = R"(vfcview - walkthrough viewer and view-frustum culling laboratory

Usage:
  vfcview [SCENE] [--culler NAME[:OPTIONS]]     open SCENE (default: the built-in factory)
)";

constexpr const char* kSceneAndCullers = R"(
SCENE is a .gltf/.glb path or a built-in scene name (--list-scenes); `--` ends the options, so
`vfcview -- -x.glb` opens a file named -x.glb. Options take their value as --opt VALUE or
--opt=VALUE (a short one as -o VALUE, -o=VALUE or -oVALUE); an option that takes one value
is given once (the capture's --culler and --occlusion may be repeated). -h is --help.
Culler options (vfc-* cullers): pc (plane coherency), oct (octant test), mask (masking),
tr (TR coherency), np (precomputed n/p indices, vfc-aabb only); the paper's section 5: nf
(near and far as one parallel pair), ic (an intersecting plane cached), io (index plane order
instead of Performer's), cone (the view cone as a pre-test); or all / none,
e.g. --culler vfc-aabb:pc,oct,np

--max-memory SIZE (any mode or subcommand; bytes, or with K, M, G or T in either case, a
fraction allowed: 4G, 1.5g, 512M): limits the process's data size, so that a scene or file
that would exceed it stops with "out of memory" (exit 2) instead of swapping.

Exit codes: 0 ok, 1 a check failed, 2 bad input or usage.
)";

int printUsage();

int printVersion() {
    std::printf("vfcview %s (git %s)\n", buildInfo().version, buildInfo().gitRevision);
    return 0;
}

int printCullers() {
    std::fputs(describeCullers().c_str(), stdout);
    return 0;
}

int printCullerConfigs() {
    for (const std::string& spec : allCullerConfigs()) std::puts(spec.c_str());
    return 0;
}

int printOccluders() {
    std::fputs(occluderListText().c_str(), stdout);
    return 0;
}

int printScenes() {
    for (const BuiltinSceneInfo& s : builtinScenes())
        std::printf("%.*s\t%.*s\n", static_cast<int>(s.name.size()), s.name.data(),
                    static_cast<int>(s.description.size()), s.description.data());
    return 0;
}

int printKeys() {
    for (const KeyBindingInfo& k : keyBindingHelp())
        std::printf("  %-10s %s\n", k.keys.c_str(), k.description.c_str());
    return 0;
}

// The top-level flags that print something and exit 0, wherever they stand before `--`. A new
// one is one row: it is parsed, and listed in --help, from here.
struct InfoFlag {
    std::string_view name;
    std::string_view alias;  // a short form, or empty
    std::string_view summary;
    int (*print)();
};

constexpr InfoFlag kInfoFlags[] = {
    {"--help", "-h", "this text", printUsage},
    {"--version", "", "the version and the git revision it was built from", printVersion},
    {"--list-cullers", "", "one culler per line: name, then description", printCullers},
    {"--list-culler-configs", "", "the --culler specs the tests run through, one per line", printCullerConfigs},
    {"--list-occluders", "", "the occlusion stages for --occlusion: name, options, description", printOccluders},
    {"--list-scenes", "", "one built-in scene per line: name, then description", printScenes},
    {"--help-keys", "", "the viewer's key bindings (what F1 lists in the window)", printKeys},
};

int printUsage() {
    std::fputs(kIntro, stdout);
    for (const InfoFlag& f : kInfoFlags)
        std::printf("  vfcview %-37s %.*s\n", std::string(f.name).c_str(),
                    static_cast<int>(f.summary.size()), f.summary.data());
    std::fputs(kSceneAndCullers, stdout);
    std::fputs("\n", stdout);
    std::fputs(std::string(viewerUsage()).c_str(), stdout);
    std::fputs("\n", stdout);
    std::fputs(std::string(headlessUsage()).c_str(), stdout);
    if (!subcommands().empty())
        std::fputs("\nSubcommands (vfcview NAME --help for each):\n", stdout);
    for (const Subcommand& sub : subcommands())
        std::printf("  %-16s %s\n", std::string(sub.name).c_str(),
                    std::string(sub.summary).c_str());
    return 0;
}

}  // namespace

int runCli(int argc, char** argv) {
    std::vector<std::string_view> args(argv + 1, argv + argc);
    if (auto e = takeMemoryLimit(args)) return cli::usageError(cli::commandName(), *e);
    if (!args.empty()) {
        for (const Subcommand& sub : subcommands())
            if (args[0] == sub.name)
                return sub.run(std::span<const std::string_view>(args).subspan(1));
    }
    // The mode: an info flag, the headless capture or the viewer. Only the flags that choose it
    // are read here; the mode's own parser then reads (and checks) the whole command line.
    const InfoFlag* info = nullptr;
    bool headless = false;
    cli::CommandParser modes;
    modes.allowOthers();
    for (const InfoFlag& f : kInfoFlags) {
        const std::string names = f.alias.empty()
                                      ? std::string(f.name)
                                      : std::string(f.alias) + "," + std::string(f.name);
        modes.flag(names, [&info, &f] {
            if (info == nullptr) info = &f;
        });
    }
    modes.flag("--headless", headless);
    if (const cli::ParseResult r = modes.parse(args); r.error)
        return cli::usageError(cli::commandName(), *r.error);
    // --help wins wherever it stands (as in every subcommand); the listings answer only when asked
    // alone, so that `--version --culler bogus` or `--list-cullers extra` is not taken as fine.
    if (info != nullptr && info->print != printUsage && args.size() != 1)
        return cli::usageError(cli::commandName(), std::string(info->name) + " takes no other arguments");
    if (info != nullptr) return info->print();
    if (headless) return runHeadlessCommand(args);
    // The viewer's options are checked before looking for a display.
    std::string error;
    const auto viewer = parseViewerOptions(args, error);
    if (!viewer) return cli::usageError(cli::commandName(), error);
    const char* display = std::getenv("DISPLAY");
    const bool noDisplay = display == nullptr || *display == '\0';
    if (noDisplay && args.empty()) return runDefaultHeadless();
    if (noDisplay)
        return cli::fail(cli::commandName(), "no display (DISPLAY is not set); use --headless");
    return runViewer(*viewer);
}

}  // namespace vfc
