#pragma once
// The traversal of a WideTree, templated on the node kernel (scalar, SSE2, AVX2). The AVX2
// instantiation lives in its own file compiled for that target alone (wide_kernels_avx2.cpp),
// which includes this header inside its target pragmas: so it holds the traversal template only,
// and everything with an inline function of its own (the lanes' types, the scalar kernel) is in
// wide_lanes.h, included before them.

#include "cull/traversal.h"
#include "cull/wide_lanes.h"
#include "cull/wide_tree.h"

#include <bit>

namespace vfc {

// `stack` holds at least tree.maxStackDepth entries. `verdicts`, when set (counting runs only),
// receives each tested original node's Classification.
template <int W, class Kernel, bool kCount>
void traverseWide(const WideTree<W>& tree, WideStackEntry* stack, const WidePlanes& pl, VisibleSet& out,
                  CullStats* stats, uint8_t* verdicts) {
    out.clear();
    if (tree.nodes.empty()) return;
    uint64_t visited = 0, outsideCount = 0, insideCount = 0, planeTests = 0, masked = 0;
    uint32_t sp = 0;
    stack[sp++] = {0, kVisitEntry, 0};
    while (sp) {
        const WideStackEntry e = stack[--sp];
        if (e.b != kVisitEntry) {
            out.addRange(e.a, e.b);
            continue;
        }
        const WideNode<W>& n = tree.nodes[e.a];
        LaneVerdicts v;
        Kernel::test(n, pl, e.mask, v);
        const uint32_t valid = (1u << n.count) - 1;
        uint32_t insideAll = valid;
        for (int p = 0; p < kPlaneCount; ++p) insideAll &= v.insidePlane[p];
        const uint32_t outside = v.outside & valid;
        const uint32_t inside = insideAll & ~outside;
        const uint32_t kept = valid & ~outside;
        const uint32_t recurse = kept & ~inside & n.internalLanes;
        if constexpr (kCount) {
            const uint32_t maskedPlanes = static_cast<uint32_t>(std::popcount(e.mask));
            visited += n.count;
            outsideCount += static_cast<uint32_t>(std::popcount(outside));
            insideCount += static_cast<uint32_t>(std::popcount(inside));
            planeTests += uint64_t(n.count) * (kPlaneCount - maskedPlanes);
            masked += uint64_t(n.count) * maskedPlanes;
            if (verdicts) {
                for (uint32_t j = 0; j < n.count; ++j) {
                    if (n.node[j] == kVirtualSlot) continue;
                    const Classification c = (outside >> j) & 1u  ? Classification::Outside
                                             : (inside >> j) & 1u ? Classification::Inside
                                                                  : Classification::Intersecting;
                    verdicts[n.node[j]] = static_cast<uint8_t>(c);
                }
            }
        }
        // Slots before the first one to recurse into are appended now; the rest are pushed in
        // reverse, so that they pop (and append) in leaf order after that subtree.
        const uint32_t first = recurse ? static_cast<uint32_t>(std::countr_zero(recurse)) : n.count;
        for (uint32_t j = 0; j < first; ++j)
            if ((kept >> j) & 1u) out.addRange(n.leafBegin[j], n.leafEnd[j]);
        for (uint32_t j = n.count; j-- > first;) {
            if (!((kept >> j) & 1u)) continue;
            if ((recurse >> j) & 1u) {
                uint32_t childMask = e.mask;
                for (int p = 0; p < kPlaneCount; ++p) childMask |= ((v.insidePlane[p] >> j) & 1u) << p;
                stack[sp++] = {n.child[j], kVisitEntry, childMask};
            } else {
                stack[sp++] = {n.leafBegin[j], n.leafEnd[j], 0};
            }
        }
    }
    if constexpr (kCount) {
        stats->nodesVisited += visited;
        stats->outside += outsideCount;
        stats->inside += insideCount;
        stats->intersecting += visited - outsideCount - insideCount;
        stats->planeTests += planeTests;
        stats->maskedPlanes += masked;
    }
}

}  // namespace vfc
