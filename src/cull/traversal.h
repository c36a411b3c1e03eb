#pragma once
// The hierarchical traversal every culler shares (section 1): OUTSIDE prunes the subtree, INSIDE
// accepts it whole, INTERSECTING recurses (a leaf is drawn). One skeleton for all cullers keeps
// comparisons honest: baselines and the paper's tests differ only in their node test.

#include "vfc/cull/culler.h"
#include "vfc/math/exact_classify.h"

#include <vector>

namespace vfc {

// Verdict entry of a node the traversal did not reach (pruned or accepted with an ancestor).
inline constexpr uint8_t kNotVisited = 0xff;

// What the traversal reads per node, 12 bytes, in depth-first order.
struct NodeTopology {
    uint32_t subtreeEnd;
    uint32_t leafBegin;
    uint32_t depth;
};

struct HotTopology {
    std::vector<NodeTopology> nodes;
    std::vector<uint32_t> leafEnd;  // read only for INSIDE subtrees
    const CullHierarchy* hierarchy = nullptr;
    std::vector<uint8_t> maskStack;  // one entry per depth, for masking
    // When set, counting runs write each visited node's Classification here (others untouched):
    // for the viewer's coloured bounding volumes and for tests.
    std::vector<uint8_t>* verdicts = nullptr;

    void build(const CullHierarchy& h);
};

// What one traversal counted, added to CullStats by the caller.
struct TraversalCounts {
    uint64_t outside = 0, inside = 0, intersecting = 0;
    TraversalCounts& operator+=(const TraversalCounts& o) {
        outside += o.outside, inside += o.inside, intersecting += o.intersecting;
        return *this;
    }
    void addTo(CullStats& stats) const {
        stats.outside += outside;
        stats.inside += inside;
        stats.intersecting += intersecting;
        stats.nodesVisited += outside + inside + intersecting;
    }
};

// Traverses the nodes [begin, end), a run of whole subtrees in depth-first order, appending to
// `out` (not cleared). `test(node, parentMask, childMask)` classifies node `node`; `childMask`
// starts as the parent's mask and the test adds the planes the node is inside. kMasking uses
// `masks` (one entry per depth; masks[depth of begin] is the run's parent mask). `verdicts`, when
// set, receives each visited node's Classification (counting runs only).
template <bool kMasking, bool kCount, class Test>
inline void traverseRange(const NodeTopology* nodes, const uint32_t* leafEnd, uint8_t* masks, uint32_t begin,
                          uint32_t end, Test&& test, VisibleSet& out, uint8_t* verdicts, TraversalCounts& counts) {
    uint64_t outside = 0, inside = 0, intersecting = 0;
    uint32_t i = begin;
    while (i < end) {
        const NodeTopology t = nodes[i];
        const uint8_t mask = kMasking ? masks[t.depth] : 0;
        uint8_t childMask = mask;
        const Classification r = test(i, mask, childMask);
        if constexpr (kCount) {
            if (verdicts) verdicts[i] = static_cast<uint8_t>(r);
        }
        if (r == Classification::Outside) {
            if constexpr (kCount) ++outside;
            i = t.subtreeEnd;
        } else if (r == Classification::Inside) {
            if constexpr (kCount) ++inside;
            out.addRange(t.leafBegin, leafEnd[i]);
            i = t.subtreeEnd;
        } else {
            if constexpr (kCount) ++intersecting;
            if (t.subtreeEnd == i + 1) {
                out.addLeaf(t.leafBegin);
            } else if constexpr (kMasking) {
                masks[t.depth + 1] = childMask;
            }
            ++i;
        }
    }
    if constexpr (kCount) counts += TraversalCounts{outside, inside, intersecting};
}

// The whole hierarchy: clears `out`, and with kCount adds the counters to *stats and records the
// verdicts when topo.verdicts is set (kNotVisited elsewhere).
template <bool kMasking, bool kCount, class Test>
inline void traverseHierarchy(HotTopology& topo, Test&& test, VisibleSet& out, CullStats* stats) {
    out.clear();
    const uint32_t n = static_cast<uint32_t>(topo.nodes.size());
    uint8_t* masks = topo.maskStack.data();
    if constexpr (kMasking) masks[0] = 0;
    uint8_t* verdicts = nullptr;
    if constexpr (kCount) {
        if (topo.verdicts) {
            topo.verdicts->assign(n, kNotVisited);
            verdicts = topo.verdicts->data();
        }
    }
    TraversalCounts counts;
    traverseRange<kMasking, kCount>(topo.nodes.data(), topo.leafEnd.data(), masks, 0, n, test, out, verdicts, counts);
    if constexpr (kCount) counts.addTo(*stats);
}

// Fills visibleLeaves and visibleTriangles from the visible set.
void countVisible(const CullHierarchy& h, const VisibleSet& v, CullStats& stats);

}  // namespace vfc
