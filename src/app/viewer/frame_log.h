#pragma once
// `--timings FILE.csv`: one row per rendered frame, written when the viewer exits. The columns
// that the headless capture's --timings also has carry the same names and formats (occlusion
// stage, pose, times, every culling and occlusion column), so the two files can be compared for
// the same poses, culler and occluder.

#include "gl/draw_counters.h"
#include "occlusion/occlusion_stats.h"
#include "vfc/cull/culler.h"
#include "vfc/math/camera_pose.h"

#include <optional>
#include <string>

namespace vfc {

struct FrameLogRow {
    int frame = 0;
    std::string culler;
    std::string occlusion;  // the occluder's spec
    CameraPose pose;  // the culling camera's
    CullStats stats;
    OcclusionStats occlusionStats;
    double frameMs = 0.0;
    DrawCounters draw;  // calls, commands, triangles, submit time
    double refitMicros = 0.0;  // objects moving: posing, refit, the cullers' updates
};

class FrameLog {
public:
    FrameLog();
    void add(const FrameLogRow& row);
    [[nodiscard]] std::optional<std::string> write(const std::string& path) const;

private:
    std::string csv_;
};

}  // namespace vfc
