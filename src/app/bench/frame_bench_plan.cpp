#include "app/bench/frame_bench_plan.h"

#include <filesystem>

#include "camera/default_viewpoint.h"
#include "camera/path_io.h"
#include "camera/path_sampling.h"

namespace vfc {

std::optional<std::string> frameBenchPaths(const BenchOptions& o, const std::string& scene,
                                           std::vector<FrameBenchPath>& out) {
    namespace fs = std::filesystem;
    out.clear();
    if (!o.cameraPath.empty()) {
        out.push_back({fs::path(o.cameraPath).filename().string(), o.cameraPath});
        return std::nullopt;
    }
    const fs::path dir(o.pathsDir);
    // The city is 12.8 km square: its one committed path is a walk down the main street
    // (scenes/README.md), the case the occlusion stage is for.
    if (scene == "city") {
        out.push_back({"street", (dir / "city-street.csv").string()});
    } else if (scene == "factory" || scene == "cell" || scene == "shopfloor") {
        for (const std::string& nav : o.navigation)
            out.push_back({nav, (dir / (scene + "-" + nav + ".csv")).string()});
    } else {
        return "--frames-rendered: no committed camera paths for scene '" + scene +
               "' (give --camera-path)";
    }
    for (const FrameBenchPath& p : out)
        if (!fs::is_regular_file(p.file))
            return "--frames-rendered: no camera path " + p.file + " (see --paths)";
    return std::nullopt;
}

std::optional<std::string> frameBenchViews(const BenchOptions& o, const Scene& scene,
                                           const std::string& file, std::vector<CaptureView>& out) {
    CameraPath path;
    if (auto e = readCameraPath(file, path)) return e;
    const double aspect = static_cast<double>(o.width) / o.height;
    const Viewpoint vp = defaultViewpoint(scene, o.hierarchy, aspect);
    out.clear();
    // The first keyframes as they are (a walk at the path's own step), unless asked to spread the
    // frames over the whole path or the path is shorter.
    const bool window = !o.spread && static_cast<size_t>(o.frames) <= path.keys.size();
    const CameraPath sampled =
        window ? CameraPath{std::vector<Keyframe>(path.keys.begin(), path.keys.begin() + o.frames)}
               : samplePath(path, o.frames);
    for (const Keyframe& k : sampled.keys)
        out.push_back(
            {k.t, k.pose,
             Projection::perspective(k.fovY.value_or(vp.fovY), aspect, vp.nearDist, vp.farDist)});
    return std::nullopt;
}

}  // namespace vfc
