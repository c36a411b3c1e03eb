#pragma once
// The occlusion stage: after the frustum culler, an Occluder removes leaves that other geometry
// hides. Like a Culler it is called once per view per frame with whole sets, never per node, and
// swapped through a registry (occluder_registry.h). It draws (a depth pass, queries), so it lives
// above the GL layer; the tests it relies on are GL-free (depth_pyramid.h, hierarchy_occlusion.h).
//
// The contract, which makes an occluder exact: `out` is a subset of the frustum culler's leaves and
// contains every leaf that owns a pixel of the frame drawn from it in canonical leaf order; so the
// frame with the stage is pixel-identical to the frame without it (docs/occlusion.md).

#include <optional>
#include <string>

#include "gl/depth_seed.h"
#include "occlusion/frame_depth_seed.h"
#include "gl/scene_gpu.h"
#include "occlusion/occlusion_stats.h"
#include "vfc/math/camera_pose.h"
#include "vfc/scene/scene.h"
#include "vfc/scene/visible_set.h"

namespace vfc {

// An occluder hides a node only when it lies more than this (window depth) behind depth that real
// geometry wrote: 16 steps of the frames' 24-bit depth buffers (RenderTarget, the viewer's window),
// so that "strictly behind" survives the frame's own depth quantization (two steps) and the float
// rounding of window depth (a step or so near 1) and never becomes a tie that the canonical draw
// order would resolve differently (docs/occlusion.md, "Why it is exact"). Far from the eye window
// depth is compressed: a larger margin would stop culling there (2^-16 kept four in five of the
// city street's far leaves, 2^-18 three in eight).
inline constexpr float kOcclusionDepthMargin = 1.0f / 1048576.0f;  // 2^-20

// The sample spread (screen_box.h) of the current context, from its GL_SUBPIXEL_BITS.
[[nodiscard]] double currentSampleSpread();

// One view of a frame, as the renderer will draw it.
struct OcclusionView {
    const SceneHierarchy* hierarchy = nullptr;  // one of the scene's hierarchies
    CameraPose pose;
    Projection projection;
    int width = 0, height = 0;  // the viewport the frame is drawn into, pixels
};

class Occluder {
public:
    virtual ~Occluder() = default;
    // The canonical spec ("none", "hiz:gpu"), as reports print it.
    [[nodiscard]] const std::string& spec() const { return spec_; }

    // Attaches to `scene`, whose GPU buffers (the renderer's) are `gpu`, in the current context;
    // both must outlive the occluder or the next init. Drops all temporal state. False with a
    // one-line `error` naming what the context lacks.
    virtual bool init(const Scene& scene, const SceneGpu& gpu, std::string& error) = 0;
    // Drops temporal state (the next frame is judged as a first frame). occlude() also calls it
    // when the hierarchy, the projection or the viewport changes between frames.
    virtual void invalidate() = 0;

    // Writes to `out` the leaves of `frustumVisible` to draw. Overwrites `stats` when given. False
    // with `error` on a GL failure (then `out` is `frustumVisible`: never fewer leaves than exact).
    // A view without pixels (a minimised window) removes nothing and drops the temporal state.
    bool occlude(const OcclusionView& view, const VisibleSet& frustumVisible, VisibleSet& out, OcclusionStats* stats,
                 std::string& error);
    // After a successful occlude(): depth the stage drew in that view, every texel that of a fragment
    // of a leaf of `out` (or the far plane), kOcclusionDepthMargin behind, for the renderer to seed
    // the frame's depth with (Renderer::draw); null when the stage drew none this frame. Made at
    // the first call (a frame that is not seeded costs nothing); valid until the next occlude().
    [[nodiscard]] const DepthSeed* depthSeed() { return seed_.get(kOcclusionDepthMargin); }

protected:
    explicit Occluder(std::string spec) : spec_(std::move(spec)) {}
    // Called by occlude() for a view with pixels, after invalidate() when the view changed.
    virtual bool occludeView(const OcclusionView& view, const VisibleSet& frustumVisible, VisibleSet& out,
                             OcclusionStats& stats, std::string& error) = 0;
    // Called by occludeView() once `out` is final, when `pass`'s image holds only the depth of
    // fragments of `out`'s leaves; `cpuDepth` is the same image on the CPU, if the occluder has it.
    void offerDepthSeed(const DepthPass& pass, const float* cpuDepth = nullptr) { seed_.offer(pass, cpuDepth); }

private:
    // What the temporal state was built for.
    struct ViewKey {
        const SceneHierarchy* hierarchy;
        Projection projection;
        int width, height;
        friend bool operator==(const ViewKey&, const ViewKey&) = default;
    };
    std::string spec_;
    std::optional<ViewKey> previousView_;
    FrameDepthSeed seed_;  // this frame's, from offerDepthSeed()
};

}  // namespace vfc
