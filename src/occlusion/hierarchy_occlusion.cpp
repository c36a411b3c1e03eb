#include "occlusion/hierarchy_occlusion.h"

#include "occlusion/screen_box.h"

namespace vfc {

void occludeHierarchy(const CullHierarchy& h, const VisibleSet& candidates, const DepthPyramid& pyramid,
                      const glm::dmat4& viewProjection, float depthMargin, VisibleSet& out,
                      HierarchyOcclusionCounts& counts) {
    out.clear();
    if (pyramid.empty()) {
        out = candidates;
        return;
    }
    const auto& ranges = candidates.ranges();
    size_t r = 0;  // the first candidate range that may still meet the node being visited
    const uint32_t nodeCount = h.nodeCount();
    uint32_t node = 0;
    while (node < nodeCount) {
        // Depth-first order visits leaf ranges left to right, so the cursor only moves forward.
        while (r < ranges.size() && ranges[r].end <= h.leafBegin[node]) ++r;
        if (r == ranges.size()) break;
        if (ranges[r].begin >= h.leafEnd[node]) {  // no candidate leaf below this node
            node = h.subtreeEnd[node];
            continue;
        }
        ++counts.nodesTested;
        const ScreenBox s = projectBox(h.aabb[node], viewProjection, pyramid.width(), pyramid.height());
        if (s.noPixels || (s.bounded && s.nearDepth > pyramid.maxDepth(s.x0, s.y0, s.x1, s.y1) + depthMargin)) {
            ++counts.nodesOccluded;
            node = h.subtreeEnd[node];
            continue;
        }
        if (h.isLeaf(node)) out.addLeaf(h.leafBegin[node]);
        ++node;
    }
}

}  // namespace vfc
