#pragma once
// The visibility oracle for occlusion culling: every leaf of a hierarchy drawn, unculled, with its
// own id into an integer framebuffer, through the same vertex transform, depth test and draw order
// as Renderer::draw. The leaves whose id survives in at least one pixel are exactly those that
// contribute to the frame, so no occlusion culler may ever cull one of them: this is the ground
// truth such cullers are tested against.

#include "gl/render_target.h"
#include "gl/scene_gpu.h"
#include "gl/shader_program.h"
#include "vfc/math/camera_pose.h"
#include "vfc/scene/scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace vfc {

struct ItemIdFrame {
    int width = 0, height = 0;
    // Rows top to bottom (as Image): 0 for the background, else the owning leaf's ordinal + 1.
    std::vector<uint32_t> ids;
    std::vector<uint64_t> pixelCount;     // per leaf ordinal
    std::vector<uint32_t> visibleLeaves;  // leaves owning at least one pixel, ascending
};

class ItemIdRenderer {
public:
    // Builds the shaders and uploads `scene` into the current context; `scene` must outlive the
    // renderer. False with a one-line `error`.
    bool init(const Scene& scene, std::string& error);

    // Objects moved (--animate): the transforms `moved` are now `transforms`' (SceneMotion).
    void objectsMoved(const std::vector<glm::mat4>& transforms, std::span<const uint32_t> moved) {
        gpu_.updateTransforms(transforms, moved);
    }
    // Draws all leaves of `h` (one of the scene's hierarchies, or a SceneMotion's copy) as seen from `pose` through
    // `projection` into an off-screen width x height target, reads the ids back and counts them.
    // Leaves the bound framebuffer unspecified. False with `error` when the target cannot be made.
    bool render(const SceneHierarchy& h, const CameraPose& pose, const Projection& projection, int width, int height,
                ItemIdFrame& out, std::string& error);

private:
    const Scene* scene_ = nullptr;
    SceneGpu gpu_;
    ShaderProgram program_;
    RenderTarget target_;
    int32_t uViewProjection_ = -1, uModel_ = -1, uId_ = -1;
};

}  // namespace vfc
