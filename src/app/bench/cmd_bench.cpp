// `vfcview bench`: reproduce the paper's Tables 1-9 on this machine (see bench_options.h).
#include "app/bench/animation_bench.h"
#include "app/bench/animation_report.h"
#include "app/bench/bench_options.h"
#include "app/bench/bench_plan.h"
#include "app/bench/bench_report.h"
#include "app/bench/bench_runner.h"
#include "app/bench/frame_bench_plan.h"
#include "app/bench/frame_bench_report.h"
#include "app/bench/frame_bench_runner.h"
#include "app/bench/scaling_bench.h"
#include "app/bench/scaling_report.h"
#include "app/cli/command_parser.h"
#include "app/common/atomic_file.h"
#include "app/common/build_info.h"
#include "app/common/distinct_files.h"
#include "app/common/scene_source.h"
#include "camera/default_viewpoint.h"
#include "camera/path_generator.h"
#include "camera/path_io.h"
#include "camera/path_sampling.h"
#include "gl/gl_loader.h"
#include "scene/builtin_scenes.h"
#include "scene/loader/scene_loader.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>

namespace vfc {
namespace {

const std::string kCommand = cli::commandName("bench");

int fail(const std::string& message) { return cli::fail(kCommand, message); }

std::string cpuModel() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    return "unknown";
}

std::string now() {
    const std::time_t t = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
    return buf;
}

// A name fit for file names and table headings: built-in names as they are, files by their stem.
std::string displayName(const std::string& scene) {
    const std::filesystem::path p(scene);
    return p.has_extension() ? p.stem().string() : scene;
}

Projection benchProjection(const Aabb& bounds) {
    // 60 degrees, 16:9, near 0.1 m, far past the whole scene.
    const double diagonal = glm::length(glm::dvec3(bounds.max) - glm::dvec3(bounds.min));
    return Projection::perspective(glm::radians(60.0), 16.0 / 9.0, 0.1, std::max(100.0, 2.0 * diagonal));
}

// What a headless capture of `scene` at `aspect` renders a camera path with: the default
// viewpoint's fov and clip distances.
Projection captureProjection(const Scene& scene, HierarchyKind kind, double aspect) {
    const Viewpoint vp = defaultViewpoint(scene, kind, aspect);
    return Projection::perspective(vp.fovY, aspect, vp.nearDist, vp.farDist);
}

// The machine, build and run facts every report starts with.
BenchContext machineContext(const BenchOptions& o) {
    BenchContext ctx;
    ctx.cpu = cpuModel();
    ctx.cores = static_cast<int>(std::thread::hardware_concurrency());
    ctx.compiler = std::string("g++ ") + __VERSION__;
    ctx.buildType = buildInfo().buildType;
    ctx.flags = buildInfo().cxxFlags;
    ctx.gitRevision = buildInfo().gitRevision;
    ctx.date = now();
    ctx.frames = o.frames;
    ctx.repeats = o.repeats;
    ctx.quick = o.quick;
    return ctx;
}

// Why a loaded scene cannot be measured by this mode (nullopt: it can).
using SceneCheck = std::function<std::optional<std::string>(const std::string& name, const Scene&)>;

// A file among several scenes that fails to load, or that the mode cannot measure, is found
// before the first scene is measured, not minutes later: after the mode's own checks, each file
// after the first is loaded once here, checked and dropped (a built-in scene is generated and
// cannot be malformed; the first scene is loaded at once anyway). Load warnings are not reported
// here or when measuring: the bench reports none.
std::optional<std::string> loadLaterSceneFiles(const std::vector<std::string>& scenes, const SceneCheck& check) {
    const auto builtins = builtinSceneNames();
    for (size_t i = 1; i < scenes.size(); ++i) {
        if (std::find(builtins.begin(), builtins.end(), scenes[i]) != builtins.end()) continue;
        Scene scene;
        std::vector<std::string> warnings;
        if (auto e = loadCliScene(scenes[i], scene, warnings)) return e;
        if (check)
            if (auto e = check(scenes[i], scene)) return e;
    }
    return std::nullopt;
}

// --animate measures scenes with moving parts only.
std::optional<std::string> nothingMoves(const std::string& name, const Scene& scene) {
    if (!scene.animation.empty()) return std::nullopt;
    return name + ": nothing in it moves (--animate moves the robots, forklifts and conveyor loads of the built-in "
                  "factory, cell and shopfloor)";
}

// --frames-rendered: every scene and path rendered with every culler x occluder (frame_bench_*.h).
int runFramesRendered(const BenchOptions& o) {
    const auto start = std::chrono::steady_clock::now();
    FrameBenchContext ctx;
    ctx.machine = machineContext(o);
    // Not pinned: the software rasterizer's threads would inherit the one CPU.
    ctx.machine.pinning = "not pinned (the GL renders on threads of its own)";
    ctx.width = o.width;
    ctx.height = o.height;
    ctx.hierarchy = o.hierarchy == HierarchyKind::Rebuilt ? "rebuilt" : "authored";
    ctx.spread = o.spread;
    // Every path is checked before the first (slow) frame.
    std::vector<std::vector<FrameBenchPath>> paths(o.scenes.size());
    for (size_t i = 0; i < o.scenes.size(); ++i)
        if (auto e = frameBenchPaths(o, o.scenes[i], paths[i])) return fail(*e);
    const SceneCheck hasHierarchy = [&o](const std::string&, const Scene& scene) { return missingHierarchy(scene, o.hierarchy); };
    if (auto e = loadLaterSceneFiles(o.scenes, hasHierarchy)) return fail(*e);
    std::string error;
    FrameBench bench;
    if (!bench.init(error)) return fail(error);
    bench.useDepthSeed(o.depthSeed);
    ctx.depthSeed = bench.seeding();
    const GlInfo info = currentGlInfo();
    ctx.glRenderer = info.renderer;
    ctx.glVersion = info.version;
    ctx.backend = std::string(bench.context().backendName());
    std::vector<FrameBenchCell> cells;
    for (size_t i = 0; i < o.scenes.size(); ++i) {
        Scene scene;
        std::vector<std::string> warnings;
        if (auto e = loadCliScene(o.scenes[i], scene, warnings)) return fail(*e);
        if (auto e = hasHierarchy(o.scenes[i], scene)) return fail(*e);
        for (const FrameBenchPath& path : paths[i]) {
            std::vector<CaptureView> views;
            if (auto e = frameBenchViews(o, scene, path.file, views)) return fail(*e);
            FrameBenchCell cell{displayName(o.scenes[i]), path.name, o.cullers, o.occluders, o.submits, {}, {}, {}};
            const std::string label = cell.scene + "/" + cell.path;
            auto progress = [&](const std::string& line) {
                const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                std::fprintf(stderr, "%s: %s: %s (%.0f s so far)\n", kCommand.c_str(), label.c_str(), line.c_str(), s);
            };
            if (!bench.measure(scene, o.hierarchy, views, o.width, o.height, o.repeats, cell, progress, error))
                return fail(label + ": " + error);
            cells.push_back(std::move(cell));
        }
    }
    ctx.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (auto e = writeFrameBenchReport(o.output, ctx, cells)) return fail(*e);
    std::printf("%s: wrote %s/report.md, frames.csv, results.json and plots\n", kCommand.c_str(), o.output.c_str());
    return 0;
}

// --scaling: every family at every size, smallest first, each scene freed before the next.
int runScaling(const BenchOptions& o) {
    const auto start = std::chrono::steady_clock::now();
    BenchContext ctx = machineContext(o);
    ctx.pinning = pinCurrentThread();
    ctx.seed = o.seed;
    ctx.projection = "60° vertical fov, 16:9, near 0.1, far " + std::to_string(static_cast<int>(kScalingFarDistance)) + " m";
    std::vector<uint64_t> sizes = o.sizes;
    std::sort(sizes.begin(), sizes.end());
    std::vector<ScalingPoint> points;
    for (const ScalingFamily family : o.families)
        for (const uint64_t leaves : sizes) {
            ScalingPoint p;
            if (auto e = measureScalingPoint(family, leaves, o.seed, o.frames, o.repeats, o.cullers, p)) return fail(*e);
            const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            std::fprintf(stderr, "%s: --scaling %s, %u leaves (%u nodes): %zu cullers x %d rounds x %d frames done (%.0f s so far)\n",
                         kCommand.c_str(), std::string(scalingFamilyName(family)).c_str(), p.cell.leaves, p.cell.nodes,
                         o.cullers.size(), o.repeats, p.cell.frames, s);
            points.push_back(std::move(p));
        }
    if (auto e = writeScalingReport(o.output, ctx, points)) return fail(*e);
    std::printf("%s: wrote %s/report.md, results.csv, results.json and plots\n", kCommand.c_str(), o.output.c_str());
    return 0;
}

// The generated path of navigation kind `nav` through the scene's hierarchy `h`.
std::optional<std::string> generatedPath(const BenchOptions& o, const Scene& scene, const CullHierarchy& h,
                                         const std::string& nav, CameraPath& out) {
    PathRequest req;
    req.sceneMin = glm::dvec3(h.aabb[0].min);
    req.sceneMax = glm::dvec3(h.aabb[0].max);
    req.frames = o.frames;
    req.seed = o.seed;
    if (!scene.viewpoints.empty()) req.start = scene.viewpoints.front().pose;
    if (auto e = pathRequestError(req)) return e;
    out = generatePath(*parseNavigationKind(nav), req);
    return std::nullopt;
}

// --animate: every scene's objects moving along every generated path, each culler with its refits.
int runAnimation(const BenchOptions& o) {
    std::vector<AnimatedVariant> variants;
    if (auto e = animatedVariants(o.cullers, variants)) return fail(*e);
    if (auto e = loadLaterSceneFiles(o.scenes, nothingMoves)) return fail(*e);
    BenchContext ctx = machineContext(o);
    ctx.pinning = pinCurrentThread();
    ctx.seed = o.seed;
    ctx.projection = "60° vertical fov, 16:9, near 0.1, far 2 × scene diagonal (≥ 100)";
    std::vector<AnimatedCell> cells;
    const auto start = std::chrono::steady_clock::now();
    for (const std::string& sceneName : o.scenes) {
        Scene scene;
        std::vector<std::string> warnings;
        if (auto e = loadScene(sceneName, SceneLoadOptions{}, scene, warnings)) return fail(*e);
        if (auto e = nothingMoves(sceneName, scene)) return fail(*e);
        const SceneHierarchy& sh = scene.authored;
        const Projection proj = benchProjection(sh.bvh.aabb[0]);
        const float bound = animatedCoordinateBound(scene, sh, o.frames);
        for (const std::string& nav : o.navigation) {
            CameraPath path;
            if (auto e = generatedPath(o, scene, sh.bvh, nav, path)) return fail(sceneName + ": " + *e);
            std::vector<Frustum> frames;
            for (const Keyframe& k : path.keys) {
                Frustum f;
                if (auto e = makeFrustum(k.pose, proj, bound, f)) return fail(nav + ": " + *e);
                frames.push_back(f);
            }
            AnimatedCell cell = measureAnimatedCell(scene, sh, frames, variants, o.repeats);
            cell.scene = displayName(sceneName);
            cell.path = nav;
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            std::fprintf(stderr, "%s: --animate %s/%s: %zu variants x %d rounds x %zu frames done (%.0f s so far)\n",
                         kCommand.c_str(), cell.scene.c_str(), nav.c_str(), variants.size(), o.repeats, frames.size(),
                         elapsed);
            cells.push_back(std::move(cell));
        }
    }
    if (auto e = writeAnimationReport(o.output, ctx, cells)) return fail(*e);
    std::printf("%s: wrote %s/report.md and results.csv\n", kCommand.c_str(), o.output.c_str());
    return 0;
}

// A given path kept in the output folder under a name a report has (report.md, results.csv, a
// plot) would be replaced by the report: refused before the run.
std::optional<std::string> cameraPathInOutput(const BenchOptions& o) {
    if (o.cameraPath.empty()) return std::nullopt;
    const NamedFile input{"--camera-path", o.cameraPath};
    if (std::filesystem::path(o.cameraPath).extension() == ".svg")
        if (auto e = writesIntoFolder({&input, 1}, NamedFile{"--output", o.output})) return e;
    for (const char* name : {"report.md", "results.csv", "results.json", "frame_counters.csv", "frames.csv"}) {
        const NamedFile result{"--output", o.output + "/" + name};
        if (auto e = collidingFiles({&input, 1}, {&result, 1})) return e;
    }
    return std::nullopt;
}

}  // namespace

int runBench(std::span<const std::string_view> args) {
    BenchOptions o;
    const auto error = parseBenchOptions(args, o);
    if (auto exit = cli::finishParse({.help = o.help, .error = error}, kCommand, kBenchUsage)) return *exit;
    // Before minutes of measuring, not after them: every scene name, and the output folder (each
    // mode then loads its later scene files before it measures: loadLaterSceneFiles).
    if (!o.scaling)
        for (const std::string& scene : o.scenes)
            if (auto e = sceneNameError(scene)) return fail(*e);
    if (auto e = cameraPathInOutput(o)) return fail(*e);
    if (auto e = checkOutputFolder(o.output + "/report.md")) return fail(*e);
    if (o.framesRendered) return runFramesRendered(o);
    if (o.scaling) return runScaling(o);
    if (o.animate) return runAnimation(o);
    CameraPath givenPath;
    if (!o.cameraPath.empty()) {
        if (auto e = readCameraPath(o.cameraPath, givenPath)) return fail(*e);
        // As a headless capture samples it: evenly spaced in time, one frame per keyframe unless
        // --frames says how many.
        givenPath = samplePath(givenPath, o.framesGiven ? o.frames : static_cast<int>(givenPath.keys.size()));
    }
    // The generated paths take the rebuilt tree where a scene has one; a given path the one asked for.
    const bool givenPathHierarchy = !o.cameraPath.empty();
    const HierarchyKind kind = givenPathHierarchy ? o.hierarchy : HierarchyKind::Rebuilt;
    const SceneCheck hasNodes = [kind, givenPathHierarchy](const std::string& name, const Scene& scene) -> std::optional<std::string> {
        if (givenPathHierarchy)
            if (auto e = missingHierarchy(scene, kind)) return e;
        if (scene.hierarchy(kind).bvh.nodeCount() == 0) return name + ": scene has no nodes to cull";
        return std::nullopt;
    };
    if (auto e = loadLaterSceneFiles(o.scenes, hasNodes)) return fail(*e);
    BenchContext ctx = machineContext(o);
    ctx.pinning = pinCurrentThread();
    ctx.frames = o.cameraPath.empty() ? o.frames : static_cast<int>(givenPath.keys.size());
    ctx.seed = o.seed;
    ctx.projection = o.cameraPath.empty() ? "60° vertical fov, 16:9, near 0.1, far 2 × scene diagonal (≥ 100)"
                                          : "the capture's: the scene's default view's fov and near/far, aspect " +
                                                std::to_string(o.width) + "x" + std::to_string(o.height);
    ctx.frameCounters = o.frameCounters;
    const std::vector<std::string> specs = benchSpecs();
    std::vector<BenchCell> cells;
    const auto start = std::chrono::steady_clock::now();
    for (const std::string& sceneName : o.scenes) {
        Scene scene;
        std::vector<std::string> warnings;
        if (auto e = loadScene(sceneName, SceneLoadOptions{}, scene, warnings)) return fail(*e);
        if (auto e = hasNodes(sceneName, scene)) return fail(*e);
        const CullHierarchy& h = scene.hierarchy(kind).bvh;
        const double aspect = o.cameraPath.empty() ? 16.0 / 9.0 : static_cast<double>(o.width) / o.height;
        const Projection proj = o.cameraPath.empty() ? benchProjection(h.aabb[0]) : captureProjection(scene, o.hierarchy, aspect);
        std::vector<std::pair<std::string, CameraPath>> paths;
        if (!o.cameraPath.empty()) {
            paths.push_back({std::filesystem::path(o.cameraPath).filename().string(), givenPath});
        } else {
            for (const std::string& nav : o.navigation) {
                CameraPath generated;
                if (auto e = generatedPath(o, scene, h, nav, generated)) return fail(sceneName + ": " + *e);
                paths.push_back({nav, std::move(generated)});
            }
        }
        for (const auto& [pathName, path] : paths) {
            std::vector<Frustum> frames;
            for (const Keyframe& k : path.keys) {
                Projection p = proj;
                if (k.fovY) p = Projection::perspective(*k.fovY, aspect, proj.nearDist, proj.farDist);
                Frustum f;
                if (auto e = makeFrustum(k.pose, p, h.coordinateBound, f)) return fail(pathName + ": " + *e);
                frames.push_back(f);
            }
            const std::string label = displayName(sceneName) + "/" + pathName;
            BenchCell cell = measureCell(h, frames, specs, o.repeats, nullptr);
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            std::fprintf(stderr, "%s: %-24s %zu variants x %d rounds x %zu frames done (%.0f s so far)\n",
                         kCommand.c_str(), label.c_str(), specs.size(), o.repeats, frames.size(), elapsed);
            cell.scene = displayName(sceneName);
            cell.path = pathName;
            cells.push_back(std::move(cell));
        }
    }
    if (auto e = writeBenchReport(o.output, ctx, cells)) return fail(*e);
    std::printf("%s: wrote %s/report.md, results.csv, results.json and plots\n", kCommand.c_str(), o.output.c_str());
    return 0;
}

}  // namespace vfc
