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

// Whether `grown` (a box already grown for rounding) is hidden piece by piece: its two halves
// along its longest axis each cover no pixel or are hidden, split again up to `splitsLeft` times.
// One nearest depth bounds a whole box from in front, so a long box seen along its length (a
// building down the street) is judged by its near end even where occluders hide its far end;
// each half has its own nearer bound and rectangle. The halves share the middle plane, so
// together they cover the box: geometry the GPU rasterizes from it lies in one of them.
bool hiddenInPieces(const Aabb& grown, const DepthPyramid& pyramid, const glm::dmat4& viewProjection, float margin,
                    int splitsLeft, uint64_t& piecesTested) {
    const glm::vec3 size = grown.max - grown.min;
    const int axis = size.x >= size.y && size.x >= size.z ? 0 : (size.y >= size.z ? 1 : 2);
    const float middle = grown.min[axis] + 0.5f * size[axis];
    Aabb halves[2] = {grown, grown};
    halves[0].max[axis] = middle;
    halves[1].min[axis] = middle;
    for (const Aabb& half : halves) {
        ++piecesTested;
        const ScreenBox s = projectGrownBox(half, viewProjection, pyramid.width(), pyramid.height());
        if (s.noPixels) continue;
        if (!s.bounded) return false;
        if (hiddenBehind(s, pyramid, margin)) continue;
        if (splitsLeft == 0 || !hiddenInPieces(half, pyramid, viewProjection, margin, splitsLeft - 1, piecesTested))
            return false;
    }
    return true;
}

// Splitting pays only for a box that covers a fair stretch of the image; a small one's halves
// read the same few texels.
bool worthSplitting(const ScreenBox& s) {
    constexpr int kMinSpanPixels = 8;
    return s.bounded && (s.x1 - s.x0 >= kMinSpanPixels || s.y1 - s.y0 >= kMinSpanPixels);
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
        // An inner node that fails is split by its children; a leaf, by halving its box.
        constexpr int kLeafSplits = 3;  // four halvings, up to 30 pieces; a visible leaf stops at its first visible one
        if (s.noPixels || (s.bounded && hiddenBehind(s, pyramid, depthMargin)) ||
            (h.isLeaf(node) && worthSplitting(s) &&
             hiddenInPieces(grownForRounding(h.aabb[node]), pyramid, viewProjection, depthMargin, kLeafSplits,
                            counts.piecesTested))) {
            ++counts.nodesOccluded;
            node = h.subtreeEnd[node];
            continue;
        }
        if (h.isLeaf(node)) out.addLeaf(h.leafBegin[node]);
        ++node;
    }
}

}  // namespace vfc
