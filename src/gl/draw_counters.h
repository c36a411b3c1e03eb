#pragma once
// What one pass over a set of leaves submitted to GL.

#include <cstdint>

namespace vfc {

struct DrawCounters {
    uint64_t drawCalls = 0;  // GL draw calls: one per draw item per-leaf, one per batch indirect
    uint64_t commands = 0;   // draws the GPU executes: per-leaf one per call, indirect one per command
    uint64_t triangles = 0;  // submitted
    double submitMs = 0.0;   // CPU time issuing the draw calls (building the commands included)
};

}  // namespace vfc
