#pragma once
// What one pass over a set of leaves submitted to GL.

#include <cstdint>

namespace vfc {

struct DrawCounters {
    uint64_t drawCalls = 0;  // GL draw calls: one per draw item per-leaf, one per batch indirect or gpu
    // Draws the GPU executes: per-leaf one per call, indirect one per command. gpu: the commands the
    // compute passes wrote (one per draw item), known once Renderer::readGpuCounters ran.
    uint64_t commands = 0;
    uint64_t triangles = 0;        // submitted (gpu: the survivors', also from readGpuCounters)
    uint64_t gpuCulledLeaves = 0;  // gpu: leaves of the given set that the compute pass culled
    bool depthSeeded = false;  // the scene pass's depth started from an occluder's (depth_seed.h)
    double submitMs = 0.0;   // CPU time issuing the draw calls (building the commands included)
};

}  // namespace vfc
