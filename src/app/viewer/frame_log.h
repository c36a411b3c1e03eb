#pragma once
// `--timings FILE.csv`: one row per rendered frame, written when the viewer exits.

#include "cull/culler.h"

#include <optional>
#include <string>

namespace vfc {

class FrameLog {
public:
    void add(int frame, const std::string& culler, const CullStats& s, double frameMs, uint64_t drawCalls);
    [[nodiscard]] std::optional<std::string> write(const std::string& path) const;

private:
    std::string csv_ = "frame,culler,cull_us,frame_ms,visible_leaves,visible_triangles,draw_calls,nodes_visited\n";
};

}  // namespace vfc
