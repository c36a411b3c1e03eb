// vfcview gen-path KIND [--scene S | --bounds X0,Y0,Z0,X1,Y1,Z1] [--frames N] [--seed K] -o
// FILE.csv
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/atomic_file.h"
#include "app/scene_source.h"
#include "app/subcommands.h"
#include "camera/path_generator.h"
#include "camera/path_io.h"
#include "scene/builtin_scenes.h"

namespace vfc {
namespace {

constexpr std::string_view kUsage =
    "Usage: vfcview gen-path KIND [--scene SCENE | --bounds X0,Y0,Z0,X1,Y1,Z1] [--frames N] "
    "[--seed K]\n"
    "                        -o FILE.csv\n"
    "Writes a camera path (docs/formats.md, Camera paths) for one of the paper's navigation "
    "kinds:\n"
    "  general      a walk from one end of the scene to the other, translating and rotating every "
    "frame\n"
    "  random       a simulated user: pure rotations, pure translations, combined motion and "
    "pauses\n"
    "  rotation     standing still, each frame rotating about one camera axis\n"
    "  translation  sliding through the scene, the orientation never changing\n"
    "The route follows SCENE's bounds (default: the built-in factory) and starts at its first\n"
    "viewpoint; --bounds gives the world box directly instead. N frames (default 300, >= 2) at\n"
    "30 per second; the same KIND, scene, N and K always give the same file.\n";

constexpr int kMaxFrames = 10'000'000;  // 720 MB of keyframes: beyond that it is a typo

struct GenPathArgs {
    std::optional<NavigationKind> kind;
    std::string scene{kDefaultSceneName};
    std::optional<std::array<double, 6>> bounds;
    int frames = 300;
    uint64_t seed = 1;
    std::string output;
};

int fail(const std::string& message) {
    std::fprintf(stderr, "vfcview gen-path: %s\n", message.c_str());
    return 2;
}

template <typename T>
bool parseWhole(std::string_view text, T& out) {
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc() && ptr == text.data() + text.size() && !text.empty();
}

std::optional<std::string> parseBounds(std::string_view text, std::array<double, 6>& out) {
    for (size_t i = 0; i < out.size(); ++i) {
        const size_t comma = text.find(',');
        if ((comma == std::string_view::npos) != (i + 1 == out.size()) ||
            !parseWhole(text.substr(0, comma), out[i]) || !std::isfinite(out[i]))
            return "--bounds needs six finite numbers X0,Y0,Z0,X1,Y1,Z1";
        text.remove_prefix(comma == std::string_view::npos ? text.size() : comma + 1);
    }
    return std::nullopt;
}

std::optional<std::string> parse(std::span<const std::string_view> args, GenPathArgs& r) {
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string_view a = args[i];
        const bool hasValue = i + 1 < args.size();
        const std::string_view value = hasValue ? args[i + 1] : std::string_view();
        if (a == "-o" || a == "--output") {
            if (!hasValue || value.empty()) return "-o needs a file name";
            r.output = std::string(args[++i]);
        } else if (a == "--scene") {
            if (!hasValue) return "--scene needs a built-in scene name or a .gltf/.glb file";
            r.scene = std::string(args[++i]);
        } else if (a == "--bounds") {
            if (!hasValue) return "--bounds needs six numbers X0,Y0,Z0,X1,Y1,Z1";
            r.bounds.emplace();
            if (auto e = parseBounds(args[++i], *r.bounds)) return e;
        } else if (a == "--frames") {
            if (!hasValue || !parseWhole(value, r.frames))
                return "--frames needs a whole number, not '" + std::string(value) + "'";
            if (r.frames < 2 || r.frames > kMaxFrames)
                return "--frames must be between 2 and " + std::to_string(kMaxFrames);
            ++i;
        } else if (a == "--seed") {
            if (!hasValue || !parseWhole(value, r.seed))
                return "--seed needs a whole number >= 0, not '" + std::string(value) + "'";
            ++i;
        } else if (a.starts_with("-") && a.size() > 1) {
            return "unknown option '" + std::string(a) + "'";
        } else if (!r.kind) {
            r.kind = parseNavigationKind(a);
            if (!r.kind)
                return "unknown KIND '" + std::string(a) + "' (one of " +
                       std::string(kNavigationKindList) + ")";
        } else {
            return "unexpected argument '" + std::string(a) + "'";
        }
    }
    if (!r.kind) return "missing KIND (one of " + std::string(kNavigationKindList) + ")";
    if (r.output.empty()) return "missing -o FILE.csv";
    return std::nullopt;
}

// The generator's view of a scene: its world bounds (the root of the authored hierarchy) and its
// first viewpoint.
std::optional<std::string> sceneBoundsFor(const std::string& scene, PathRequest& r) {
    Scene s;
    std::vector<std::string> warnings;
    if (auto e = loadCliScene(scene, s, warnings)) return e;
    for (const std::string& w : warnings)
        std::fprintf(stderr, "vfcview gen-path: warning: %s\n", w.c_str());
    const CullHierarchy& h = s.hierarchy(HierarchyKind::Authored).bvh;
    if (h.nodeCount() == 0 || h.aabb[0].empty())
        return scene + ": scene has no geometry to walk through";
    r.sceneMin = glm::dvec3(h.aabb[0].min);
    r.sceneMax = glm::dvec3(h.aabb[0].max);
    if (!s.viewpoints.empty()) r.start = s.viewpoints.front().pose;
    return std::nullopt;
}

}  // namespace

int runGenPath(std::span<const std::string_view> args) {
    for (const std::string_view a : args)
        if (a == "--help" || a == "-h") {
            std::fputs(std::string(kUsage).c_str(), stdout);
            return 0;
        }
    GenPathArgs a;
    if (auto e = parse(args, a)) return fail(*e + " (try vfcview gen-path --help)");

    PathRequest request;
    request.frames = a.frames;
    request.seed = a.seed;
    if (a.bounds) {
        const auto& b = *a.bounds;
        request.sceneMin = {b[0], b[1], b[2]};
        request.sceneMax = {b[3], b[4], b[5]};
    } else if (auto e = sceneBoundsFor(a.scene, request)) {
        return fail(*e);
    }
    if (auto e = pathRequestError(request)) return fail(*e);

    const CameraPath path = generatePath(*a.kind, request);
    if (auto e = pathError(path)) return fail("internal error: generated path is invalid: " + *e);
    if (auto e = writeFileAtomically(a.output, formatCsvPath(path))) return fail(*e);
    std::fprintf(stderr, "vfcview gen-path: wrote %d frames of %s navigation to %s\n", a.frames,
                 std::string(navigationKindName(*a.kind)).c_str(), a.output.c_str());
    return 0;
}

}  // namespace vfc
