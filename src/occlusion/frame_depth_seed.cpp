#include "occlusion/frame_depth_seed.h"

#include "gl/gl_loader.h"

namespace vfc {

const DepthSeed* FrameDepthSeed::get(float margin) {
    if (!pass_) return nullptr;
    if (made_) return &seed_;
    if (softwareGl_ < 0) softwareGl_ = currentGlInfo().softwareRenderer() ? 1 : 0;
    if (cpuDepth_ || softwareGl_) {
        const float* depth = cpuDepth_;
        if (!depth) {  // a read-back is a memory copy on software GL
            pass_->readDepth(readBack_);
            depth = readBack_.data();
        }
        packed_.upload(depth, pass_->width(), pass_->height(), margin);
        seed_ = packed_.seed();
    } else {
        seed_ = pass_->seed(margin);
    }
    made_ = true;
    return &seed_;
}

}  // namespace vfc
