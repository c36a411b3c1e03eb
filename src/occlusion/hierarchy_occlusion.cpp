#include "occlusion/hierarchy_occlusion.h"

#include "occlusion/screen_box.h"

namespace vfc {
namespace {

// The box's nearest depth against the pyramid's maximum over its rectangle; where that fails,
// against the maximum over just the texels its silhouette (the hull of its projected corners) may
// touch: an oblique box's rectangle reaches far past its silhouette, into sky or distant depth
// that the box itself could never cover.
bool hiddenBehind(const ScreenBox& s, const DepthPyramid& pyramid, float margin) {
    if (s.nearDepth > pyramid.maxDepth(s.x0, s.y0, s.x1, s.y1) + margin) return true;
    const float stopAt = s.nearDepth - margin;  // a texel this deep or deeper: not hidden
    if (stopAt <= 0.0f) return false;
    constexpr int kSilhouetteSpan = 16;  // texels across: up to 16^2 reads, each with up to 8 edge tests
    const SilhouetteTest silhouette(s);
    return pyramid.maxDepthWhere(s.x0, s.y0, s.x1, s.y1, kSilhouetteSpan, stopAt,
                                 [&](int x0, int y0, int x1, int y1) { return silhouette.touches(x0, y0, x1, y1); }) <
           stopAt;
}

}  // namespace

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
        if (s.noPixels || (s.bounded && hiddenBehind(s, pyramid, depthMargin))) {
            ++counts.nodesOccluded;
            node = h.subtreeEnd[node];
            continue;
        }
        if (h.isLeaf(node)) out.addLeaf(h.leafBegin[node]);
        ++node;
    }
}

}  // namespace vfc
