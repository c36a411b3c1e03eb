#pragma once
// The bounding-volume hierarchy that cullers traverse: flat arrays in depth-first order, no
// pointers. Node 0 is the root; the subtree of node i is the index range [i, subtreeEnd[i]), so a
// culler skips a rejected subtree with one load. Leaves are numbered in depth-first order too
// (leaf ordinals); an accepted subtree is the contiguous leaf range [leafBegin[i], leafEnd[i]).
//
// Invariants (checked by validate()): depth-first layout, every child's AABB, OBB and sphere
// contained in its parent's, leafNode/leafBegin/leafEnd consistent, coordinateBound covering
// every volume.

#include "vfc/math/bounds.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vfc {

struct CullHierarchy {
    std::vector<uint32_t> subtreeEnd;
    std::vector<int32_t> parent;  // -1 for the root
    std::vector<uint32_t> depth;  // root = 0
    std::vector<Aabb> aabb;       // world space, per node
    std::vector<Obb> obb;
    std::vector<Sphere> sphere;
    std::vector<uint32_t> leafBegin, leafEnd;  // per node, a range of leaf ordinals
    std::vector<uint32_t> leafNode;            // leaf ordinal -> node index
    std::vector<uint32_t> leafTriangles;       // leaf ordinal -> triangles drawn for it
    std::vector<uint64_t> leafTrianglePrefix;  // size leafCount + 1, prefix sums of leafTriangles
    std::vector<uint32_t> nodePayload;         // per node, owner-defined (e.g. a draw-item index)
    float coordinateBound = 0.0f;              // max |coordinate| over every node volume
    uint32_t maxDepth = 0;

    [[nodiscard]] uint32_t nodeCount() const { return static_cast<uint32_t>(subtreeEnd.size()); }
    [[nodiscard]] uint32_t leafCount() const { return static_cast<uint32_t>(leafNode.size()); }
    [[nodiscard]] bool isLeaf(uint32_t node) const { return subtreeEnd[node] == node + 1; }
    [[nodiscard]] uint64_t trianglesInLeafRange(uint32_t begin, uint32_t end) const {
        return leafTrianglePrefix[end] - leafTrianglePrefix[begin];
    }
    // Empty when every invariant holds, else a description of the first violation.
    [[nodiscard]] std::optional<std::string> validate() const;
};

}  // namespace vfc
