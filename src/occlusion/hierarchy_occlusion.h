#pragma once
// The hierarchical occlusion test: walk the culling hierarchy over the leaves a frustum culler
// kept, and drop every subtree whose box lies entirely behind a depth pyramid. GL-free: it needs
// only the hierarchy, the pyramid and the view-projection that produced it.

#include <cstdint>
#include <glm/mat4x4.hpp>

#include "occlusion/depth_pyramid.h"
#include "occlusion/screen_box.h"
#include "vfc/scene/cull_hierarchy.h"
#include "vfc/scene/visible_set.h"

namespace vfc {

struct HierarchyOcclusionCounts {
    uint64_t nodesTested = 0;    // boxes compared with the pyramid
    uint64_t nodesOccluded = 0;  // of those, found behind it (their subtrees are skipped)
    uint64_t texelsTested = 0;   // texels compared one by one with a box's face depths (its nearest depth did not do)
};

// How strictly "behind" is meant: a box is hidden only where it lies more than `depthMargin`
// (window depth) behind the pyramid, and covers a pixel where that pixel's centre lies within
// `sampleSpread` (pixels) of its projection (screen_box.h).
struct OcclusionTolerances {
    float depthMargin = 0.0f;
    double sampleSpread = kWorstSampleSpread;
    // The leaves that own a pixel of the depth the pyramid was built from (pixel_owners.h; null:
    // none). Such a leaf is kept untested, and a node over one is not tested but split: the depth
    // holds that leaf's own fragments, and a fragment snapped onto a pixel centre can lie in front
    // of its box, so the leaf could be hidden by itself (docs/occlusion.md).
    const VisibleSet* owners = nullptr;
};

// Writes to `out` the leaves of `candidates` (sorted ranges of leaf ordinals of `h`) that are not
// proven hidden: a node over no owner (above) is hidden when it covers no pixel (screen_box.h), or
// when its screen rectangle is bounded and its nearest depth lies more than the depth margin
// behind the pyramid's maximum over that rectangle, or over the texels of it that the box's
// silhouette may touch, or, texel by texel, the depth of its front faces over each texel does
// (box_depth_bound.h). Every
// leaf of a hidden node is hidden too (its box is inside the node's). The pyramid must have been
// rendered with `viewProjection` at its own width and height. An empty pyramid hides nothing.
void occludeHierarchy(const CullHierarchy& h, const VisibleSet& candidates, const DepthPyramid& pyramid,
                      const glm::dmat4& viewProjection, const OcclusionTolerances& tolerances, VisibleSet& out,
                      HierarchyOcclusionCounts& counts);

}  // namespace vfc
