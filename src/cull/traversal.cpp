#include "cull/traversal.h"

namespace vfc {

void HotTopology::build(const CullHierarchy& h) {
    hierarchy = &h;
    const uint32_t n = h.nodeCount();
    nodes.resize(n);
    leafEnd.resize(n);
    for (uint32_t i = 0; i < n; ++i) {
        nodes[i] = NodeTopology{h.subtreeEnd[i], h.leafBegin[i], h.depth[i]};
        leafEnd[i] = h.leafEnd[i];
    }
    maskStack.assign(static_cast<size_t>(h.maxDepth) + 2, 0);
}

void countVisible(const CullHierarchy& h, const VisibleSet& v, CullStats& stats) {
    uint64_t leaves = 0, triangles = 0;
    for (const LeafRange& r : v.ranges()) {
        leaves += r.end - r.begin;
        triangles += h.trianglesInLeafRange(r.begin, r.end);
    }
    stats.visibleLeaves = leaves;
    stats.visibleTriangles = triangles;
}

}  // namespace vfc
