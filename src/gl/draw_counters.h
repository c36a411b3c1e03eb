#pragma once
// What one pass over a set of leaves submitted to GL.

#include <cstdint>

namespace vfc {

struct DrawCounters {
    uint64_t drawCalls = 0;
    uint64_t triangles = 0;  // submitted
    double submitMs = 0.0;   // CPU time issuing the draw calls
};

}  // namespace vfc
