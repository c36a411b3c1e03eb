#pragma once
// An occluder's seed of the frame's depth (gl/depth_seed.h), made only when the renderer asks for
// it: packed on the CPU on software GL, from the depth the occluder holds there or reads back,
// where the copy it allows costs a tenth of the float pass; the float depth texture itself on a
// hardware GPU (docs/occlusion.md, "Seeding the frame's depth").

#include <vector>

#include "gl/depth_pass.h"
#include "gl/depth_seed.h"

namespace vfc {

class FrameDepthSeed {
public:
    // This frame's depth, `pass`'s image (and `cpuDepth`, the same image on the CPU, or null), holds
    // only fragments of the leaves the frame draws; both must stay unchanged until withdraw().
    void offer(const DepthPass& pass, const float* cpuDepth) {
        pass_ = &pass;
        cpuDepth_ = cpuDepth;
        made_ = false;
    }
    // Nothing is vouched for (a new frame, a failed one).
    void withdraw() { pass_ = nullptr; }
    // The seed of the offered depth, `margin` behind (made at the first call after offer()); null
    // when nothing is offered. Needs the occluder's context current.
    [[nodiscard]] const DepthSeed* get(float margin);

private:
    const DepthPass* pass_ = nullptr;
    const float* cpuDepth_ = nullptr;
    bool made_ = false;
    DepthSeed seed_;
    PackedDepthSeed packed_;
    std::vector<float> readBack_;
    int softwareGl_ = -1;  // unknown until the first seed is made
};

}  // namespace vfc
