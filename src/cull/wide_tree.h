#pragma once
// The hierarchy collapsed into a W-wide tree (W = 4 or 8) whose nodes hold their children's
// boxes in structure-of-arrays form, so that one node visit tests all W children against a plane
// in one SIMD operation (docs/culling.md "Wide hierarchies and the flat batch").
//
// Collapsing: a wide node's slots start as an original node's children; while they fit, an
// internal slot is replaced in place by its own children (the one with most leaves first), so
// the tree skips intermediate nodes whose test would decide nothing new. A node with more than W
// children gets virtual slots: a run of consecutive children under the union of their boxes.
// Slots stay in depth-first order, so the leaves a traversal emits stay in leaf order and a slot
// always covers one contiguous leaf range.

#include "vfc/scene/cull_hierarchy.h"

#include <cstdint>
#include <vector>

namespace vfc {

inline constexpr uint32_t kNoWideChild = 0xffffffffu;  // the slot is an original leaf
inline constexpr uint32_t kVirtualSlot = 0xffffffffu;  // the slot is not an original node

template <int W>
struct alignas(32) WideNode {
    // Per slot: the box as bound[0..2] = min x, y, z and bound[3..5] = max x, y, z (the layout
    // the n/p-vertex indices of WidePlanes index). NaN for an empty or non-finite box and for
    // unused slots: NaN is never outside and never inside, so such a slot is never culled.
    float bound[6][W];
    uint32_t child[W];      // the wide node below the slot, or kNoWideChild for a leaf
    uint32_t leafBegin[W];  // the slot's leaf range
    uint32_t leafEnd[W];
    uint32_t node[W];  // the original node, or kVirtualSlot
    uint32_t count;         // slots used, 1..W
    uint32_t internalLanes; // bit j: slot j has a wide node below it
};

template <int W>
struct WideTree {
    std::vector<WideNode<W>> nodes;  // nodes[0] is the root; empty for an empty hierarchy
    uint32_t maxStackDepth = 0;      // what a traversal needs at most (entries), set by build
    void build(const CullHierarchy& h);
};

extern template struct WideTree<4>;
extern template struct WideTree<8>;

}  // namespace vfc
