#pragma once
// Draws a scene's visible leaves. The renderer knows scenes and visible sets, never cullers: it
// draws the draw items of the given leaves in ascending leaf order, so culling can never change a
// pixel (an invisible item contributes no fragments, and the order of the others is the same).
// It submits them one draw call per item or batched into multi-draw-indirect calls in that same
// order, or (gpu) lets compute passes cull the given leaves against the frustum and write those
// calls' commands (docs/drawing.md): all give identical pixels.

#include "draw/submit_mode.h"
#include "gl/depth_seed.h"
#include "gl/draw_counters.h"
#include "gl/gpu_culler.h"
#include "gl/gpu_timer.h"
#include "gl/indirect_submitter.h"
#include "gl/scene_gpu.h"
#include "gl/shader_program.h"
#include "vfc/math/camera_pose.h"
#include "vfc/scene/scene.h"
#include "vfc/scene/visible_set.h"

#include <memory>
#include <optional>
#include <string>

namespace vfc {

class Renderer {
public:
    // Builds the shaders and uploads `scene` into the current context for the submission `mode`
    // asks for (auto: indirect on a hardware context that allows it, else per-leaf); `scene` must
    // outlive the renderer. False with a one-line `error`, also when an explicit indirect or gpu is refused.
    bool init(const Scene& scene, SubmitMode mode, std::string& error);
    // The submission in use: PerLeaf, Indirect or Gpu.
    [[nodiscard]] SubmitMode submitMode() const { return gpu_.submitMode(); }
    // Bytes of the per-frame buffers: the stream buffers the indirect path has grown to, or the gpu
    // path's culling buffers (0 per-leaf).
    [[nodiscard]] size_t streamBufferBytes() const;
    [[nodiscard]] bool gpuTimingAvailable() const { return timer_.available(); }
    // The scene's buffers, for passes that draw the same geometry (an occluder's depth pass).
    [[nodiscard]] const SceneGpu& gpu() const { return gpu_; }

    // Objects moved (--animate, SceneMotion): the transforms `moved` are now `transforms`' and the
    // volumes of the nodes `changed` of `h` were refit. Updates the matrices every pass draws with
    // (the occluders' depth passes share them) and, under gpu, the compute culler's leaf boxes.
    void objectsMoved(const SceneHierarchy& h, const std::vector<glm::mat4>& transforms,
                      std::span<const uint32_t> moved, std::span<const uint32_t> changed);
    // The objects stopped moving, or the moving hierarchy was replaced: the matrices go back to
    // the scene's own and the GPU culler forgets its per-hierarchy tables (a new motion's copy of
    // a hierarchy may sit where the old one did).
    void motionReset();
    // Clears the bound framebuffer and draws the leaves of `visible` (leaf ordinals of `h`, one of
    // the scene's hierarchies or a SceneMotion's copy of one) as seen from `pose` through `projection`.
    // With a `seed` (the occluder's Occluder::depthSeed() for this very view and set) the depth
    // starts from it instead of the far plane where it fits the framebuffer and no clip plane is
    // set: the same pixels, fewer fragments shaded (depth_seed.h).
    void draw(const SceneHierarchy& h, const VisibleSet& visible, const CameraPose& pose,
              const Projection& projection, DrawCounters& counters, const DepthSeed* seed = nullptr);
    // A world-space plane (a, b, c, d): geometry where a x + b y + c z + d < 0 is not drawn, until
    // cleared with nullopt. For looking into a model from outside (the observer's cut-away).
    void setClipPlane(std::optional<glm::vec4> plane) { clipPlane_ = plane; }
    // gpu: the latest draw's GPU-side counts (commands, triangles, culled leaves) into `counters`,
    // a small read-back; call it when the frame is finished. Does nothing in the other modes.
    void readGpuCounters(DrawCounters& counters) const {
        if (gpuCulled_ && gpuCuller_) gpuCuller_->readCounters(counters);
    }
    // gpu: the compute culler (tests force its read-back path and read its survivors); else null.
    [[nodiscard]] GpuCuller* gpuCuller() { return gpuCuller_.get(); }
    // The latest GPU time (see GpuTimer::latestMs).
    [[nodiscard]] std::optional<double> gpuMs(bool wait) { return timer_.latestMs(wait); }

private:
    void drawPerLeaf(const SceneHierarchy& h, const VisibleSet& visible, DrawCounters& counters);
    const Scene* scene_ = nullptr;
    SceneGpu gpu_;
    IndirectSubmitter submitter_;
    std::unique_ptr<GpuCuller> gpuCuller_;  // gpu only
    bool gpuCulled_ = false;                // the latest draw went through gpuCuller_
    ShaderProgram program_;
    DepthSeedPass seedPass_;
    GpuTimer timer_;
    std::optional<glm::vec4> clipPlane_;
    struct Uniforms {
        int32_t viewProjection, model, normalMatrix, baseColor, hasTexture, texture, lightDir, clipPlane;
    } u_{};
};

}  // namespace vfc
