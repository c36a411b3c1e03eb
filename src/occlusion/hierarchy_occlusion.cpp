#include "occlusion/hierarchy_occlusion.h"

#include <algorithm>
#include <cmath>

#include "occlusion/box_depth_bound.h"
#include "occlusion/screen_box.h"

namespace vfc {
namespace {

// Where the box's nearest depth does not clear the pyramid's maximum over its rectangle: against
// the maximum over just the texels its silhouette (the hull of its projected corners) may
// touch: an oblique box's rectangle reaches far past its silhouette, into sky or distant depth
// that the box itself could never cover.
bool hiddenBehind(const ScreenBox& s, const SilhouetteTest& silhouette, const DepthPyramid& pyramid, float margin) {
    const float stopAt = s.nearDepth - margin;  // a texel this deep or deeper: not hidden
    if (stopAt <= 0.0f) return false;
    constexpr int kSilhouetteSpan = 16;  // texels across: up to 16^2 reads, each with up to 8 edge tests
    return pyramid.maxDepthWhere(s.x0, s.y0, s.x1, s.y1, kSilhouetteSpan, stopAt,
                                 [&](int x0, int y0, int x1, int y1) { return silhouette.touches(x0, y0, x1, y1); }) <
           stopAt;
}

// Where the box's nearest depth does not clear the pyramid, texel by texel with the depth of the
// box's front faces over each texel (box_depth_bound.h), descending to finer texels where one fails.
bool hiddenTexelByTexel(const ScreenBox& s, const SilhouetteTest& silhouette, const Aabb& grown,
                        const DepthPyramid& pyramid, const DepthBoundView& view, float margin, uint64_t& texelsTested) {
    constexpr int kStartSpan = 4;  // texels across at the first level tried
    constexpr int kBudget = 256;   // texel reads before the box is given up as unproven
    const BoxDepthBound bound(grown, view, s.sampleSpread);
    return pyramid.behindEverywhere(
        s.x0, s.y0, s.x1, s.y1, kStartSpan, margin,
        [&](int x0, int y0, int x1, int y1) {
            ++texelsTested;
            const double d = std::clamp(bound.lowerBound(x0, y0, x1, y1) - s.depthRounding, 0.0, 1.0);
            return std::max(s.nearDepth, std::nextafter(static_cast<float>(d), 0.0f));  // rounded down
        },
        [&](int x0, int y0, int x1, int y1) { return silhouette.touches(x0, y0, x1, y1); }, kBudget);
}

// One box (not yet grown) hidden: it covers no pixel, or its nearest depth or its faces' depths
// lie behind the pyramid.
bool boxHidden(const Aabb& box, const DepthPyramid& pyramid, const glm::dmat4& viewProjection,
               const DepthBoundView& view, const OcclusionTolerances& tolerances, HierarchyOcclusionCounts& counts) {
    const float margin = tolerances.depthMargin;
    if (box.empty()) return false;  // as projectBox: no bound, kept
    const Aabb grown = grownForRounding(box);
    const ScreenBox s = projectGrownBox(grown, viewProjection, pyramid.width(), pyramid.height(), tolerances.sampleSpread);
    if (s.noPixels) return true;
    if (!s.bounded) return false;
    if (s.nearDepth > pyramid.maxDepth(s.x0, s.y0, s.x1, s.y1) + margin) return true;
    // The silhouette, built once for both finer tests.
    const SilhouetteTest silhouette(s);
    return hiddenBehind(s, silhouette, pyramid, margin) ||
           hiddenTexelByTexel(s, silhouette, grown, pyramid, view, margin, counts.texelsTested);
}

}  // namespace

void occludeHierarchy(const CullHierarchy& h, const VisibleSet& candidates, const DepthPyramid& pyramid,
                      const glm::dmat4& viewProjection, const OcclusionTolerances& tolerances, VisibleSet& out,
                      HierarchyOcclusionCounts& counts) {
    out.clear();
    if (pyramid.empty()) {
        out = candidates;
        return;
    }
    const auto& ranges = candidates.ranges();
    size_t r = 0;  // the first candidate range that may still meet the node being visited
    static const std::vector<LeafRange> kNone;
    const auto& owners = tolerances.owners ? tolerances.owners->ranges() : kNone;
    size_t o = 0;  // likewise for the leaves that own a pixel of the pyramid's depth
    const DepthBoundView view = DepthBoundView::of(viewProjection, pyramid.width(), pyramid.height());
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
        while (o < owners.size() && owners[o].end <= h.leafBegin[node]) ++o;
        const bool overOwner = o < owners.size() && owners[o].begin < h.leafEnd[node];
        // A node over an owner is split untested: it cannot be hidden. Any other inner node that
        // is not hidden is split by its children.
        if (!overOwner) {
            ++counts.nodesTested;
            if (boxHidden(h.aabb[node], pyramid, viewProjection, view, tolerances, counts)) {
                ++counts.nodesOccluded;
                node = h.subtreeEnd[node];
                continue;
            }
        }
        if (h.isLeaf(node)) out.addLeaf(h.leafBegin[node]);
        ++node;
    }
}

}  // namespace vfc
