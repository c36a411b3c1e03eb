#pragma once
// The hierarchical occlusion test: walk the culling hierarchy over the leaves a frustum culler
// kept, and drop every subtree whose box lies entirely behind a depth pyramid. GL-free: it needs
// only the hierarchy, the pyramid and the view-projection that produced it.

#include <cstdint>
#include <glm/mat4x4.hpp>

#include "occlusion/depth_pyramid.h"
#include "vfc/scene/cull_hierarchy.h"
#include "vfc/scene/visible_set.h"

namespace vfc {

struct HierarchyOcclusionCounts {
    uint64_t nodesTested = 0;    // boxes compared with the pyramid
    uint64_t nodesOccluded = 0;  // of those, found behind it (their subtrees are skipped)
    uint64_t piecesTested = 0;   // pieces of leaf boxes compared with it (a leaf not hidden whole)
};

// Writes to `out` the leaves of `candidates` (sorted ranges of leaf ordinals of `h`) that are not
// proven hidden: a node is hidden when it covers no pixel (screen_box.h), or when its screen
// rectangle is bounded and its nearest depth lies more than `depthMargin` behind the pyramid's
// maximum over that rectangle, or over the texels of it that the box's silhouette may touch; a
// leaf also when the halves of its box (and their halves, a few times) are each hidden. Every
// leaf of a hidden node is hidden too (its box is inside the node's). The pyramid must have been
// rendered with `viewProjection` at its own width and height. An empty pyramid hides nothing.
void occludeHierarchy(const CullHierarchy& h, const VisibleSet& candidates, const DepthPyramid& pyramid,
                      const glm::dmat4& viewProjection, float depthMargin, VisibleSet& out,
                      HierarchyOcclusionCounts& counts);

}  // namespace vfc
