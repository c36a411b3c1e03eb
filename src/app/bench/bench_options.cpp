#include "app/bench/bench_options.h"

#include "app/bench/animation_bench.h"
#include "app/bench/scaling_bench.h"
#include "app/cli/option_values.h"
#include "camera/path_generator.h"
#include "occlusion/occluder_registry.h"
#include "vfc/cull/registry.h"

#include <algorithm>
#include <cmath>

namespace vfc {
namespace {

// Culler specs hold commas of their own ("vfc-aabb:pc,oct"): a piece that names no culler continues
// the options of the spec before it, so "simd-aabb,vfc-aabb:pc,oct" is two specs.
std::vector<std::string> splitCullerList(std::string_view text) {
    std::vector<std::string> specs;
    for (const std::string& piece : cli::splitList(text)) {
        const bool continues = !specs.empty() && specs.back().find(':') != std::string::npos &&
                               piece.find(':') == std::string::npos && !findCuller(piece);
        if (continues)
            specs.back() += "," + piece;
        else
            specs.push_back(piece);
    }
    return specs;
}

// A leaf count: "250000" or "1e6" (a whole number either way), 1..kScalingMaxLeaves.
std::optional<uint64_t> parseLeafCount(const std::string& text) {
    double v = 0;
    if (!cli::parseNumber(text, v) || !(v >= 1) || v > double(kScalingMaxLeaves) || v != std::floor(v))
        return std::nullopt;
    return static_cast<uint64_t>(v);
}

}  // namespace

std::optional<std::string> parseBenchOptions(std::span<const std::string_view> args,
                                             BenchOptions& o) {
    bool repeatsGiven = false, scenesGiven = false, stagesGiven = false;
    cli::CommandParser p(kBenchUsage);
    p.option("--scenes",
             [&](std::string_view option, const std::string& v) -> std::optional<std::string> {
                 scenesGiven = true;
                 o.scenes = cli::splitList(v);
                 if (o.scenes.empty() || std::find(o.scenes.begin(), o.scenes.end(), "") != o.scenes.end())
                     return cli::badValue(option, "a list of scenes, none of them empty", v);
                 return std::nullopt;
             });
    bool navGiven = false;
    p.option("--nav",
             [&](std::string_view option, const std::string& v) -> std::optional<std::string> {
                 navGiven = true;
                 o.navigation = cli::splitList(v);
                 if (o.navigation.empty())
                     return cli::badValue(option, "a list of " + std::string(kNavigationKindList), v);
                 for (const std::string& n : o.navigation)
                     if (!parseNavigationKind(n))
                         return cli::badValue(option,
                                              "a list of " + std::string(kNavigationKindList), v);
                 return std::nullopt;
             });
    const cli::Setter frames = cli::wholeNumber(o.frames, 2);
    p.option("--frames", [&](std::string_view option, const std::string& v) {
        o.framesGiven = true;
        return frames(option, v);
    });
    const cli::Setter repeats = cli::wholeNumber(o.repeats, 1);
    p.option("--repeats", [&](std::string_view option, const std::string& v) {
        repeatsGiven = true;
        return repeats(option, v);
    });
    p.option("--camera-path", o.cameraPath);
    bool seedGiven = false;
    const cli::Setter seed = cli::wholeNumber<uint64_t>(o.seed);
    p.option("--seed", [&](std::string_view option, const std::string& v) {
        seedGiven = true;
        return seed(option, v);
    });
    bool hierarchyGiven = false;
    const cli::Setter hierarchy = cli::hierarchyKind(o.hierarchy);
    p.option("--hierarchy", [&](std::string_view option, const std::string& v) {
        hierarchyGiven = true;
        return hierarchy(option, v);
    });
    p.flag("--spread", o.spread);
    p.flagPair("--depth-seed", "--no-depth-seed",
               [&](bool on) { o.depthSeed = on ? DepthSeedMode::On : DepthSeedMode::Off; });
    bool resolutionGiven = false;
    const cli::Setter resolution = cli::resolution(o.width, o.height);
    p.option("--resolution", [&](std::string_view option, const std::string& v) {
        resolutionGiven = true;
        return resolution(option, v);
    });
    bool outputGiven = false, sizesGiven = false;
    p.option("--output", cli::nonEmptyText(o.output, &outputGiven));
    p.flag("--scaling", o.scaling);
    p.flag("--animate", o.animate);
    p.option("--sizes", [&](std::string_view option, const std::string& v) -> std::optional<std::string> {
        sizesGiven = true;
        o.sizes.clear();
        for (const std::string& piece : cli::splitList(v)) {
            const auto n = parseLeafCount(piece);
            if (!n) return cli::badValue(option, "a list of leaf counts from 1 to 1e7 (e.g. 1e3,1e6,250000)", v);
            o.sizes.push_back(*n);
        }
        if (o.sizes.empty()) return cli::badValue(option, "a list of leaf counts from 1 to 1e7 (e.g. 1e3,1e6,250000)", v);
        // Smallest first, each once: a plot over the sizes.
        std::sort(o.sizes.begin(), o.sizes.end());
        o.sizes.erase(std::unique(o.sizes.begin(), o.sizes.end()), o.sizes.end());
        return std::nullopt;
    });
    bool familiesGiven = false;
    p.option("--families", [&](std::string_view option, const std::string& v) -> std::optional<std::string> {
        familiesGiven = true;
        o.families.clear();
        for (const std::string& piece : cli::splitList(v)) {
            const auto f = parseScalingFamily(piece);
            if (!f) return cli::badValue(option, "a list of " + std::string(kScalingFamilyList), v);
            if (std::find(o.families.begin(), o.families.end(), *f) == o.families.end()) o.families.push_back(*f);
        }
        if (o.families.empty()) return cli::badValue(option, "a list of " + std::string(kScalingFamilyList), v);
        return std::nullopt;
    });
    p.flag("--frame-counters", o.frameCounters);
    p.flag("--quick", o.quick);
    p.flag("--frames-rendered", o.framesRendered);
    bool cullersGiven = false;
    p.option("--cullers", [&](std::string_view option, const std::string& v) -> std::optional<std::string> {
        cullersGiven = true;
        o.cullers = splitCullerList(v);
        // Each once: a report row per culler.
        std::vector<std::string> unique;
        for (const std::string& c : o.cullers)
            if (std::find(unique.begin(), unique.end(), c) == unique.end()) unique.push_back(c);
        o.cullers = std::move(unique);
        if (o.cullers.empty()) return cli::badValue(option, "a list of culler specs", v);
        for (const std::string& spec : o.cullers)
            if (auto e = cli::cullerSpecError(spec)) return std::string(option) + ": " + *e;
        return std::nullopt;
    });
    p.option("--occlusion", [&](std::string_view option, const std::string& v) -> std::optional<std::string> {
        stagesGiven = true;
        o.occluders = cli::splitList(v);
        if (o.occluders.empty()) return cli::badValue(option, "a list of occluder specs", v);
        for (const std::string& spec : o.occluders)
            if (auto e = occluderSpecError(spec)) return std::string(option) + ": " + *e;
        return std::nullopt;
    });
    p.option("--submit", [&](std::string_view option, const std::string& v) -> std::optional<std::string> {
        stagesGiven = true;
        o.submits.clear();
        for (const std::string& name : cli::splitList(v)) {
            const auto mode = parseSubmitMode(name);
            if (!mode) return cli::badValue(option, "a list of auto, indirect, per-leaf, gpu", v);
            o.submits.push_back(*mode);
        }
        if (o.submits.empty()) return cli::badValue(option, "a list of auto, indirect, per-leaf, gpu", v);
        return std::nullopt;
    });
    bool pathsGiven = false;
    p.option("--paths", cli::nonEmptyText(o.pathsDir, &pathsGiven));
    const cli::ParseResult r = p.parse(args);
    o.help = r.help;
    if (r.error) return r.error;
    if (int(o.scaling) + int(o.framesRendered) + int(o.animate) > 1)
        return "--scaling, --frames-rendered and --animate are different runs: choose one";
    if ((sizesGiven || familiesGiven) && !o.scaling) return "--sizes and --families need --scaling";
    if (cullersGiven && !o.scaling && !o.framesRendered && !o.animate)
        return "--cullers needs --frames-rendered, --scaling or --animate";
    if ((stagesGiven || o.spread || o.depthSeed != DepthSeedMode::Auto || pathsGiven) && !o.framesRendered)
        return "--occlusion, --submit, --spread, --paths and --[no-]depth-seed need --frames-rendered";
    if (o.scaling) {
        if (scenesGiven || navGiven || !o.cameraPath.empty() || hierarchyGiven || resolutionGiven || o.frameCounters)
            return "--scaling generates its scenes and walk: --scenes, --nav, --camera-path, --hierarchy, --resolution "
                   "and --frame-counters do not apply";
        if (!cullersGiven) o.cullers = defaultScalingSpecs();
        if (o.quick && !sizesGiven) o.sizes = {1'000, 10'000};
        if (!o.framesGiven) o.frames = o.quick ? kScalingQuickFrames : kScalingFrames;
        if (!repeatsGiven) o.repeats = o.quick ? 1 : kScalingRepeats;
        if (!outputGiven) o.output = "out/scaling";
        return std::nullopt;
    }
    if (o.animate) {
        if (!o.cameraPath.empty() || hierarchyGiven || resolutionGiven || o.frameCounters)
            return "--animate culls the generated paths of the authored hierarchies: --camera-path, --hierarchy, "
                   "--resolution and --frame-counters do not apply";
        if (!cullersGiven) o.cullers = defaultAnimationSpecs();
        if (o.quick && !o.framesGiven) o.frames = 60;
        if (!repeatsGiven) o.repeats = o.quick ? 1 : kAnimationRepeats;
        if (!outputGiven) o.output = "out/animation";
        return std::nullopt;
    }
    if (o.framesRendered) {
        // It renders the committed walks (or --camera-path) and writes its counters into frames.csv.
        if (seedGiven || o.frameCounters)
            return "--frames-rendered renders the committed paths and writes every frame's counters to frames.csv: "
                   "--seed and --frame-counters do not apply";
        // Rendering costs about a thousand times culling: fewer frames and rounds by default, and
        // the city, whose street walk is the case occlusion is for. A folder of its own, so that it
        // does not overwrite the culling bench's report.
        if (!scenesGiven) o.scenes.push_back("city");
        if (!outputGiven) o.output = "out/frames";
        if (!o.framesGiven) o.frames = o.quick ? kFrameBenchQuickFrames : kFrameBenchFrames;
        if (!repeatsGiven) o.repeats = o.quick ? 1 : kFrameBenchRepeats;
        return std::nullopt;
    }
    // The culling bench's generated paths cull the rebuilt hierarchy where a scene has one, with
    // the bench's own projection; a given path is culled as a capture of it would be.
    if ((hierarchyGiven || resolutionGiven) && o.cameraPath.empty())
        return "--hierarchy and --resolution need --camera-path (or --frames-rendered)";
    // --quick sets only the defaults: --frames and --repeats win wherever they stand.
    if (o.quick && !o.framesGiven) o.frames = 60;
    if (o.quick && !repeatsGiven) o.repeats = 3;
    return std::nullopt;
}

}  // namespace vfc
