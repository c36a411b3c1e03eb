#pragma once
// Draws a scene's visible leaves. The renderer knows scenes and visible sets, never cullers: it
// draws the draw items of the given leaves in ascending leaf order, so culling can never change a
// pixel (an invisible item contributes no fragments, and the order of the others is the same).

#include "gl/draw_counters.h"
#include "gl/gpu_timer.h"
#include "gl/scene_gpu.h"
#include "gl/shader_program.h"
#include "vfc/math/camera_pose.h"
#include "vfc/scene/scene.h"
#include "vfc/scene/visible_set.h"

#include <optional>
#include <string>

namespace vfc {

class Renderer {
public:
    // Builds the shaders and uploads `scene` into the current context; `scene` must outlive the
    // renderer. False with a one-line `error`.
    bool init(const Scene& scene, std::string& error);
    [[nodiscard]] bool gpuTimingAvailable() const { return timer_.available(); }
    // The scene's buffers, for passes that draw the same geometry (an occluder's depth pass).
    [[nodiscard]] const SceneGpu& gpu() const { return gpu_; }

    // Clears the bound framebuffer and draws the leaves of `visible` (leaf ordinals of `h`, which
    // must be one of the scene's hierarchies) as seen from `pose` through `projection`.
    void draw(const SceneHierarchy& h, const VisibleSet& visible, const CameraPose& pose,
              const Projection& projection, DrawCounters& counters);
    // A world-space plane (a, b, c, d): geometry where a x + b y + c z + d < 0 is not drawn, until
    // cleared with nullopt. For looking into a model from outside (the observer's cut-away).
    void setClipPlane(std::optional<glm::vec4> plane) { clipPlane_ = plane; }
    // The latest GPU time (see GpuTimer::latestMs).
    [[nodiscard]] std::optional<double> gpuMs(bool wait) { return timer_.latestMs(wait); }

private:
    const Scene* scene_ = nullptr;
    SceneGpu gpu_;
    ShaderProgram program_;
    GpuTimer timer_;
    std::optional<glm::vec4> clipPlane_;
    struct Uniforms {
        int32_t viewProjection, model, normalMatrix, baseColor, hasTexture, texture, lightDir, clipPlane;
    } u_{};
};

}  // namespace vfc
