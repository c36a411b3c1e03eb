#pragma once
// `--timings FILE.csv`: one row per rendered frame, written when the viewer exits. The columns
// that the headless capture's --timings also has carry the same names and formats (pose, times,
// every culling counter), so the two files can be compared for the same poses and culler.

#include "vfc/cull/culler.h"
#include "vfc/math/camera_pose.h"

#include <optional>
#include <string>

namespace vfc {

struct FrameLogRow {
    int frame = 0;
    std::string culler;
    CameraPose pose;  // the culling camera's
    CullStats stats;
    double frameMs = 0.0, submitMs = 0.0;
    uint64_t drawCalls = 0, triangles = 0;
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
