#pragma once
// `hiz`: hierarchical depth occlusion, two-phase in time. The leaves that were drawn last frame and
// pass this frame's frustum are the occluders: their depth is drawn into a private buffer, reduced
// to a max-depth pyramid, and the hierarchy over the frustum's leaves is tested against it; what
// is not proven hidden is drawn, and becomes next frame's occluders. The pyramid is built on the
// CPU from a read-back of the depth (`hiz:cpu`) or on the GPU by fragment passes, reading back only
// its coarser levels (`hiz:gpu`); docs/occlusion.md has the measurements behind the default.

#include "gl/depth_pass.h"
#include "occlusion/depth_pyramid.h"
#include "occlusion/hierarchy_occlusion.h"
#include "occlusion/occluder.h"
#include "occlusion/pixel_owners.h"

namespace vfc {

// Auto: the GPU on a hardware renderer, the CPU on a software one (where a read-back is a copy).
enum class PyramidBuild : uint8_t { Auto, Cpu, Gpu };

class HizOccluder final : public Occluder {
public:
    HizOccluder(std::string spec, PyramidBuild build) : Occluder(std::move(spec)), build_(build) {}
    bool init(const Scene& scene, const SceneGpu& gpu, std::string& error) override;
    void invalidate() override;
    // What builds the pyramid (Auto resolved by init).
    [[nodiscard]] PyramidBuild pyramidBuild() const { return build_; }

    // Occluders of a frame without history: this many of the frustum's leaves that cover the most
    // pixels (occluder_selection.h).
    static constexpr size_t kFirstFrameOccluders = 256;

private:
    bool occludeView(const OcclusionView& view, const VisibleSet& frustumVisible, VisibleSet& out,
                     OcclusionStats& stats, std::string& error) override;

    // Pixels [x0, x1] x [y0, y1], inclusive (empty when x1 < x0).
    struct PixelRect {
        int x0, y0, x1, y1;
    };
    // Reads the depth pass back into pyramid_ (hiz:cpu), or reduces it on the GPU and reads back
    // the levels (hiz:gpu).
    bool reducePyramid(const OcclusionView& view, std::string& error);
    // reducePyramid, then every pixel's item id into ids_ and owners_, adding the time to stats.
    bool buildPyramid(const OcclusionView& view, OcclusionStats& stats, std::string& error);
    // The same after `added` was drawn over the depth pass, where those leaves may have written:
    // depth (hiz:cpu) and ids are read back only there.
    bool updatePyramid(const OcclusionView& view, const VisibleSet& added, const glm::dmat4& viewProjection,
                       OcclusionStats& stats, std::string& error);
    // Reads the pass's item ids of the pixels `r` into ids_ and finds owners_ again.
    void readOwners(const OcclusionView& view, const PixelRect& r);
    // occludeHierarchy of `candidates` against pyramid_ (owners_ untested), adding the time to stats.
    void testHierarchy(const OcclusionView& view, const VisibleSet& candidates, const glm::mat4& viewProjection,
                       VisibleSet& out, HierarchyOcclusionCounts& counts, OcclusionStats& stats) const;

    PyramidBuild build_;
    const Scene* scene_ = nullptr;
    DepthPass depthPass_;
    DepthPyramid pyramid_;
    double sampleSpread_ = kWorstSampleSpread;  // from the context's sub-pixel bits (screen_box.h)
    std::vector<float> depth_;
    // The depth pass's owner of each pixel (draw item + 1; rows bottom first), a rectangle's worth
    // read back, and the leaves owning any pixel.
    std::vector<uint32_t> ids_, idRect_;
    PixelOwners pixelOwners_;
    VisibleSet owners_;
    // Temporal state: last frame's drawn leaves.
    VisibleSet previous_;
};

}  // namespace vfc
