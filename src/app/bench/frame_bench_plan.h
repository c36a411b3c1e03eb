#pragma once
// What `vfcview bench --frames-rendered` renders: per scene, the committed camera paths (or the
// one --camera-path gives), sampled into the views a headless capture of them would render.

#include <optional>
#include <string>
#include <vector>

#include "app/bench/bench_options.h"
#include "app/headless/capture_run.h"
#include "vfc/scene/scene.h"

namespace vfc {

struct FrameBenchPath {
    std::string name;  // navigation kind, "street", or the --camera-path file name
    std::string file;
};

// The paths of built-in scene `scene` (its committed files, which must exist) or --camera-path's.
// An error line names a scene without committed paths or a missing file.
[[nodiscard]] std::optional<std::string> frameBenchPaths(const BenchOptions& o,
                                                         const std::string& scene,
                                                         std::vector<FrameBenchPath>& out);

// `o.frames` views of the path in `file`, evenly spaced in time (samplePath, as the capture samples
// it), with the projection the capture gives them: the scene's default view's fov (unless a
// keyframe has its own) and clip distances, the aspect of --resolution.
[[nodiscard]] std::optional<std::string> frameBenchViews(const BenchOptions& o, const Scene& scene,
                                                         const std::string& file,
                                                         std::vector<CaptureView>& out);

}  // namespace vfc
