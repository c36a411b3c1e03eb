#include "vfc/scene/cull_hierarchy.h"

#include <cmath>

namespace vfc {
namespace {

bool poisoned(const CullHierarchy& h, uint32_t i) {
    return !isFinite(h.aabb[i]) || !isFinite(h.obb[i]) || !isFinite(h.sphere[i]);
}

}  // namespace

std::optional<std::string> CullHierarchy::validate() const {
    const uint32_t n = nodeCount();
    if (parent.size() != n || depth.size() != n || aabb.size() != n || obb.size() != n || sphere.size() != n ||
        leafBegin.size() != n || leafEnd.size() != n || nodePayload.size() != n)
        return "per-node arrays differ in size";
    if (n == 0) return std::nullopt;
    if (parent[0] != -1 || subtreeEnd[0] != n) return "node 0 is not the root of the whole tree";
    if (leafTriangles.size() != leafNode.size() || leafTrianglePrefix.size() != leafNode.size() + 1)
        return "leaf arrays differ in size";
    for (uint32_t i = 1; i < n; ++i) {
        const int32_t p = parent[i];
        if (p < 0 || static_cast<uint32_t>(p) >= i) return "node " + std::to_string(i) + " is not after its parent";
        if (subtreeEnd[i] <= i || subtreeEnd[i] > subtreeEnd[p])
            return "node " + std::to_string(i) + " subtree range is not nested in its parent's";
        if (depth[i] != depth[p] + 1) return "node " + std::to_string(i) + " depth is not parent depth + 1";
        if (poisoned(*this, i)) {
            if (!poisoned(*this, p)) return "node " + std::to_string(p) + " is finite but has a non-finite child";
            continue;
        }
        // Containment with a tolerance of a few ulps of the coordinates involved.
        const float tol = 1e-5f * (coordinateBound + 1.0f);
        if (!contains(aabb[p], aabb[i], tol)) return "AABB of node " + std::to_string(i) + " leaves its parent's";
        if (!contains(sphere[p], sphere[i], tol)) return "sphere of node " + std::to_string(i) + " leaves its parent's";
        if (!contains(obb[p], obb[i], tol)) return "OBB of node " + std::to_string(i) + " leaves its parent's";
    }
    uint32_t leaves = 0;
    for (uint32_t i = 0; i < n; ++i) {
        if (leafBegin[i] != leaves) return "leafBegin of node " + std::to_string(i) + " is wrong";
        if (isLeaf(i)) {
            if (leaves >= leafNode.size() || leafNode[leaves] != i) return "leafNode is inconsistent";
            ++leaves;
        }
    }
    for (uint32_t i = 0; i < n; ++i) {
        const uint32_t expectedEnd = subtreeEnd[i] < n ? leafBegin[subtreeEnd[i]] : leaves;
        if (leafEnd[i] != expectedEnd) return "leafEnd of node " + std::to_string(i) + " is wrong";
    }
    return std::nullopt;
}

}  // namespace vfc
