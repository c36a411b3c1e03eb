#include "app/headless/headless_capture.h"

#include "app/common/scene_memory.h"

#include "app/common/process_memory.h"

#include "app/common/atomic_file.h"
#include "app/common/distinct_files.h"
#include "app/headless/capture_run.h"
#include "app/cli/command_parser.h"
#include "app/common/fnv_hash.h"
#include "app/common/output_template.h"
#include "app/common/scene_source.h"
#include "camera/default_viewpoint.h"
#include "camera/path_io.h"
#include "camera/path_sampling.h"
#include "scene/builtin_scenes.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

namespace vfc {
namespace {

int inputError(const std::string& message) { return cli::fail(cli::commandName(), message); }

// Fixed-step views: the path sampled at evenly spaced times (one per keyframe by default), or
// the default viewpoint repeated.
std::vector<CaptureView> captureViews(const HeadlessOptions& o, const std::optional<CameraPath>& path,
                                      const Viewpoint& vp) {
    const double aspect = static_cast<double>(o.width) / o.height;
    std::vector<CaptureView> views;
    if (!path) {
        views.assign(static_cast<size_t>(o.frames.value_or(1)),
                     CaptureView{0.0, vp.pose, Projection::perspective(vp.fovY, aspect, vp.nearDist, vp.farDist)});
        // A still camera's frames still pass in time for what moves: the animation clock's step.
        if (o.animate)
            for (size_t k = 0; k < views.size(); ++k) views[k].t = static_cast<double>(k) * kAnimationStepSeconds;
        return views;
    }
    const CameraPath sampled = samplePath(*path, o.frames.value_or(static_cast<int>(path->keys.size())));
    for (const Keyframe& k : sampled.keys)
        views.push_back({k.t, k.pose, Projection::perspective(k.fovY.value_or(vp.fovY), aspect, vp.nearDist, vp.farDist)});
    return views;
}

// Whether a result file would overwrite an input or another result; before anything is read or
// made (the frames' files, which depend on the path's length, are checked once it is read).
std::optional<std::string> checkDistinctFiles(const HeadlessOptions& o) {
    const NamedFile inputs[] = {{"--camera-path", o.cameraPath}, {"SCENE", existingFile(o.scene)}};
    const NamedFile outputs[] = {{"--timings", o.timings}, {"--summary", o.summary}, {"--dump-visible", o.dumpVisible}};
    return collidingFiles(inputs, outputs);
}

// Checks the output template against the run's shape and that every result folder is writable,
// before any work is done.
// Every result file of the run: the timings, summary and visible sets, then each frame's file the
// template names (its first three entries are the former).
std::vector<NamedFile> resultFiles(const HeadlessOptions& o, int frames) {
    std::vector<NamedFile> outputs = {{"--timings", o.timings}, {"--summary", o.summary}, {"--dump-visible", o.dumpVisible}};
    std::string error;
    const auto t = parseOutputTemplate(o.output, error);
    if (!t || o.output.empty()) return outputs;
    for (int frame = 0; frame < (t->hasFrame ? frames : 1); ++frame)
        for (const std::string& culler : o.cullers)
            for (const std::string& occluder : o.occluders)
                outputs.push_back({"--output", expandOutputTemplate(*t, frame, culler, occluder)});
    return outputs;
}

// The frames' files against the inputs, the other results and the reference folder.
std::optional<std::string> checkFrameFiles(const HeadlessOptions& o, int frames) {
    const std::vector<NamedFile> outputs = resultFiles(o, frames);
    const NamedFile inputs[] = {{"--camera-path", o.cameraPath}, {"SCENE", existingFile(o.scene)}};
    if (auto e = collidingFiles(inputs, outputs)) return e;
    return writesIntoFolder(std::span(outputs).subspan(3), NamedFile{"--reference", o.reference});
}

// Once the scene is read: its other files (a .gltf's buffers and images) against the results.
std::optional<std::string> checkSceneFiles(const HeadlessOptions& o, const Scene& scene, int frames) {
    std::vector<NamedFile> inputs;
    for (const std::string& f : scene.sideFiles) inputs.push_back({"SCENE's buffer or image", f});
    return inputs.empty() ? std::nullopt : collidingFiles(inputs, resultFiles(o, frames));
}

std::optional<std::string> checkOutputs(const HeadlessOptions& o, int frames) {
    if (o.cullers.empty()) return "no culler given";
    if (!o.reference.empty()) {
        std::error_code ec;
        if (!std::filesystem::is_directory(o.reference, ec))
            return "--reference " + o.reference +
                   (std::filesystem::exists(o.reference, ec) ? ": is not a folder" : ": no such folder");
    }
    if (!o.output.empty()) {
        std::string error;
        const auto t = parseOutputTemplate(o.output, error);
        if (!t) return error;
        if (frames > 1 && !t->hasFrame)
            return "--output '" + o.output + "' needs a {frame} placeholder for " + std::to_string(frames) + " frames";
        if (o.cullers.size() > 1 && !t->hasCuller)
            return "--output '" + o.output + "' needs a {culler} placeholder for several cullers";
        if (o.occluders.size() > 1 && !t->hasOcclusion)
            return "--output '" + o.output + "' needs an {occlusion} placeholder for several occluders";
        if (auto e = checkFrameFiles(o, frames)) return e;
        // Every culler and occluder may write into its own folder (a placeholder in a directory).
        for (const std::string& culler : o.cullers)
            for (const std::string& occluder : o.occluders)
                if (auto e = prepareOutputFolder(expandOutputTemplate(*t, 0, culler, occluder))) return e;
    }
    for (const std::string* file : {&o.timings, &o.summary, &o.dumpVisible})
        if (!file->empty())
            if (auto e = prepareOutputFolder(*file)) return e;
    return std::nullopt;
}

}  // namespace

int runHeadlessCapture(const HeadlessOptions& o, const Scene* givenScene) {
    const auto start = std::chrono::steady_clock::now();
    std::optional<CameraPath> path;
    CaptureContext ctx;
    if (auto e = checkDistinctFiles(o)) return inputError(*e);
    if (!o.cameraPath.empty()) {
        path.emplace();
        // The fingerprint of the text that was parsed: read once (a pipe cannot be read again,
        // and a file may have changed since).
        std::string bytes;
        if (auto e = readCameraPath(o.cameraPath, *path, &bytes)) return inputError(*e);
        ctx.cameraPathHash = hashHex(fnv1a({reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()}));
        ctx.cameraPath = o.cameraPath;
    }
    const int frames = o.frames.value_or(path ? static_cast<int>(path->keys.size()) : 1);
    if (auto e = checkOutputs(o, frames)) return inputError(*e);

    Scene loaded;
    if (!givenScene) {
        std::vector<std::string> warnings;
        if (auto e = loadCliScene(o.scene.empty() ? std::string_view(kDefaultSceneName) : o.scene, loaded, warnings))
            return inputError(*e);
        cli::warn("vfcview", warnings);
    }
    const Scene& scene = givenScene ? *givenScene : loaded;
    if (auto e = checkSceneFiles(o, scene, frames)) return inputError(*e);
    if (auto e = missingHierarchy(scene, o.hierarchy)) return inputError(*e);
    if (o.animate && scene.animation.empty())
        return inputError(scene.source + ": nothing in it moves (--animate moves the robots, forklifts and conveyor "
                                         "loads of the built-in factory, cell and shopfloor)");
    const SceneHierarchy& h = scene.hierarchy(o.hierarchy);
    const double aspect = static_cast<double>(o.width) / o.height;
    const std::vector<CaptureView> views = captureViews(o, path, defaultViewpoint(scene, o.hierarchy, aspect));

    ctx.width = o.width;
    ctx.height = o.height;
    ctx.projection = views.front().projection;
    ctx.sceneName = scene.name;
    ctx.sceneSource = scene.source;
    ctx.sceneHash = hashHex(sceneGeometryHash(scene));
    ctx.sceneTriangles = scene.triangleCount;
    ctx.sceneDrawItems = scene.drawItems.size();
    ctx.hierarchy = &h == &scene.rebuilt ? "rebuilt" : "authored";
    ctx.hierarchyNodes = h.bvh.nodeCount();
    ctx.hierarchyLeaves = h.bvh.leafCount();
    ctx.animate = o.animate;
    ctx.sceneCpuBytes = sceneMemory(scene).total();
    ctx.frames = static_cast<int>(views.size());
    ctx.warmup = o.warmup;
    ctx.cullers = o.cullers;
    ctx.occluders = o.occluders;

    CaptureResult result;
    const int rc = runCapture(o, scene, views, ctx, result);
    if (rc == 2) {
        // A run stopped part-way (a full disk, a vanished output folder) keeps the timings of
        // the frames it rendered; the summary describes whole runs only.
        std::string message = result.error;
        if (!o.timings.empty() && !result.records.empty()) {
            if (auto e = writeFileAtomically(o.timings, timingsCsv(ctx, result.records)))
                message += " (the timings could not be kept either: " + *e + ")";
            else
                message += " (the timings of the frames rendered, " + std::to_string(result.records.size()) +
                           " rows, are in " + o.timings + ")";
        }
        return inputError(message);
    }
    ctx.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ctx.peakRssMib = static_cast<double>(peakResidentBytes()) / (1024.0 * 1024.0);
    if (!o.reference.empty()) ctx.referenceMismatches = result.referenceMismatches;

    if (!o.timings.empty())
        if (auto e = writeFileAtomically(o.timings, timingsCsv(ctx, result.records))) return inputError(*e);
    if (!o.summary.empty())
        if (auto e = writeFileAtomically(o.summary, summaryJson(ctx, result.records))) return inputError(*e);
    if (!o.dumpVisible.empty())
        if (auto e = writeFileAtomically(o.dumpVisible, result.visible.text())) return inputError(*e);
    if (!o.quiet)
        std::fprintf(stderr, "vfcview: %d frame(s) of '%s' rendered with %s (%s) in %.2f s\n", ctx.frames,
                     cli::oneLine(scene.name).c_str(), ctx.backend.c_str(), ctx.glRenderer.c_str(), ctx.wallSeconds);
    if (rc == 1)
        std::fprintf(stderr, "vfcview: %d frame(s) differ from the references in %s\n", result.referenceMismatches,
                     o.reference.c_str());
    return rc;
}

int runHeadlessCommand(std::span<const std::string_view> args) {
    std::string error;
    const auto o = parseHeadlessOptions(args, error);
    if (!o) return cli::usageError(cli::commandName(), error);
    return runHeadlessCapture(*o);
}

int runDefaultHeadless() {
    HeadlessOptions o;
    o.scene = kDefaultSceneName;
    o.backend = HeadlessBackend::OsMesa;
    o.output = "out/vfcview-default.png";
    o.cullers = {"vfc-aabb:all"};
    o.warmup = 0;
    o.quiet = true;
    const int rc = runHeadlessCapture(o);
    if (rc == 0)
        std::printf("vfcview: no display found; rendered a headless capture of '%s' to %s (use --headless for more)\n",
                    std::string(kDefaultSceneName).c_str(), o.output.c_str());
    return rc;
}

}  // namespace vfc
