#include "vfc/scene/hierarchy_builder.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace vfc {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// A non-finite child makes its ancestors' volumes non-finite too: where its geometry is cannot be
// known, so no ancestor may be culled either.
void poison(Aabb& a, Obb& o, Sphere& s) {
    a.min = a.max = glm::vec3(kNaN);
    o.center = o.half = glm::vec3(kNaN);
    s.center = glm::vec3(kNaN);
    s.radius = kNaN;
}

float maxAbsCoordinate(const Aabb& b) {
    return std::max({std::fabs(b.min.x), std::fabs(b.min.y), std::fabs(b.min.z), std::fabs(b.max.x),
                     std::fabs(b.max.y), std::fabs(b.max.z)});
}

float volume(const Obb& b) { return b.half.x * b.half.y * b.half.z; }

// The parent OBB must contain the child OBBs: it is fitted to their corners, as the smallest of
// three boxes: the principal axes of the corners, the world axes, and the axes of the largest
// child. The last keeps a deep chain of nested groups from growing: boxing a rotated box in
// other axes grows it by up to sqrt(3), level after level (a 3,000-deep chain reached 1e24),
// while the largest child's own axes add only what the other children stick out.
Obb smallestParentObb(std::span<const glm::vec3> childCorners, const Obb* largestChild) {
    Obb best = obbFromPoints(childCorners);
    auto consider = [&](const Obb& candidate) {
        if (!candidate.empty() && (best.empty() || volume(candidate) < volume(best))) best = candidate;
    };
    consider(obbFromAabb(aabbFromPoints(childCorners)));
    if (largestChild) consider(obbFromPointsWithAxes(childCorners, largestChild->axes));
    return best;
}

// Subtree ends, the inner volumes and the leaf tables of a hierarchy laid out depth-first whose
// parent, depth, payload and volumes are set (groups' volumes empty: a group without children is
// an empty leaf). In depth-first order children follow their parent, so walking positions
// backwards sees every child before its parent.
void fitBottomUp(CullHierarchy& h, std::span<const uint32_t> triangles) {
    const auto n = static_cast<uint32_t>(h.parent.size());
    h.subtreeEnd.resize(n);
    std::vector<glm::vec3> points;  // the children's OBB corners, reused from node to node
    for (int32_t pos = static_cast<int32_t>(n) - 1; pos >= 0; --pos) {
        const auto first = static_cast<uint32_t>(pos) + 1;
        if (first >= n || h.parent[first] != pos) {
            h.subtreeEnd[pos] = first;
            if (!isFinite(h.aabb[pos]) || !isFinite(h.obb[pos]) || !isFinite(h.sphere[pos]))
                poison(h.aabb[pos], h.obb[pos], h.sphere[pos]);
            continue;
        }
        uint32_t end = first;
        Aabb box;
        Sphere sphere;
        bool poisoned = false;
        // Children of `pos` are the nodes at pos + 1, then at each child's subtree end. Counted
        // first: a flat file's root has millions, and growing the corner list copied it over.
        size_t children = 0;
        for (uint32_t c = first; c < n && h.parent[c] == pos; c = h.subtreeEnd[c]) ++children;
        points.clear();
        points.reserve(8 * children);
        const Obb* largestChild = nullptr;
        for (uint32_t c = first; c < n && h.parent[c] == pos; c = h.subtreeEnd[c]) {
            end = h.subtreeEnd[c];
            if (!isFinite(h.aabb[c]) || !isFinite(h.sphere[c]) || !isFinite(h.obb[c])) {
                poisoned = true;
                continue;
            }
            box.expand(h.aabb[c]);
            sphere = merge(sphere, h.sphere[c]);
            if (!h.obb[c].empty()) {
                for (int k = 0; k < 8; ++k) points.push_back(h.obb[c].corner(k));
                if (!largestChild || volume(h.obb[c]) > volume(*largestChild)) largestChild = &h.obb[c];
            }
        }
        h.subtreeEnd[pos] = end;
        h.aabb[pos] = box;
        h.sphere[pos] = sphere;
        h.obb[pos] = smallestParentObb(points, largestChild);
        if (poisoned) poison(h.aabb[pos], h.obb[pos], h.sphere[pos]);
    }
    h.leafTriangles.clear();
    for (uint32_t pos = 0; pos < n; ++pos)
        if (h.subtreeEnd[pos] == pos + 1) h.leafTriangles.push_back(triangles[pos]);
    finalizeHierarchy(h);
}

}  // namespace

int32_t HierarchyBuilder::addGroup(int32_t parent, uint32_t payload) {
    assert(parent < static_cast<int32_t>(nodes_.size()));
    nodes_.push_back(Node{parent, false, 0, payload, {}, {}, {}});
    return static_cast<int32_t>(nodes_.size() - 1);
}

int32_t HierarchyBuilder::addLeaf(int32_t parent, std::span<const glm::vec3> points, uint32_t triangles,
                                  uint32_t payload) {
    nodes_.push_back(Node{parent, true, triangles, payload, aabbFromPoints(points), obbFromPoints(points),
                          sphereFromPoints(points)});
    return static_cast<int32_t>(nodes_.size() - 1);
}

int32_t HierarchyBuilder::addLeafBox(int32_t parent, const Aabb& box, uint32_t triangles, uint32_t payload) {
    return addLeafVolumes(parent, box, obbFromAabb(box), sphereAround(box), triangles, payload);
}

int32_t HierarchyBuilder::addLeafVolumes(int32_t parent, const Aabb& aabb, const Obb& obb, const Sphere& sphere,
                                         uint32_t triangles, uint32_t payload) {
    nodes_.push_back(Node{parent, true, triangles, payload, aabb, obb, sphere});
    return static_cast<int32_t>(nodes_.size() - 1);
}

CullHierarchy HierarchyBuilder::build() const {
    CullHierarchy h;
    if (nodes_.empty()) return h;
    const size_t n = nodes_.size();
    // Each handle's children, in the order they were added, as one table (a vector per node cost
    // a heap block per node: a tenth of a 2-million-node import's peak memory).
    std::vector<uint32_t> childBegin(n + 1, 0);
    for (size_t i = 1; i < n; ++i) {
        assert(nodes_[i].parent >= 0 && nodes_[i].parent < static_cast<int32_t>(i));
        ++childBegin[static_cast<size_t>(nodes_[i].parent) + 1];
    }
    for (size_t i = 0; i < n; ++i) childBegin[i + 1] += childBegin[i];
    std::vector<int32_t> childList(n > 0 ? n - 1 : 0);
    {
        std::vector<uint32_t> fill(childBegin.begin(), childBegin.end() - 1);
        for (size_t i = 1; i < n; ++i) childList[fill[static_cast<size_t>(nodes_[i].parent)]++] = static_cast<int32_t>(i);
    }
    auto childrenOf = [&](int32_t handle) {
        return std::span<const int32_t>(childList.data() + childBegin[static_cast<size_t>(handle)],
                                        childList.data() + childBegin[static_cast<size_t>(handle) + 1]);
    };
    h.parent.resize(n);
    h.depth.resize(n);
    h.aabb.resize(n);
    h.obb.resize(n);
    h.sphere.resize(n);
    h.nodePayload.resize(n);
    std::vector<uint32_t> triangles(n, 0);
    // Iterative pre-order walk (deep trees must not overflow the stack).
    std::vector<std::pair<int32_t, int32_t>> stack{{0, -1}};  // (handle, parent position)
    for (int32_t pos = 0; !stack.empty(); ++pos) {
        auto [handle, parentPos] = stack.back();
        stack.pop_back();
        const Node& node = nodes_[static_cast<size_t>(handle)];
        h.parent[pos] = parentPos;
        h.depth[pos] = parentPos < 0 ? 0 : static_cast<uint16_t>(h.depth[parentPos] + 1);
        h.nodePayload[pos] = node.payload;
        h.aabb[pos] = node.aabb;
        h.obb[pos] = node.obb;
        h.sphere[pos] = node.sphere;
        triangles[pos] = node.triangles;
        const auto kids = childrenOf(handle);
        for (auto it = kids.rbegin(); it != kids.rend(); ++it) stack.push_back({*it, pos});
    }
    fitBottomUp(h, triangles);
    return h;
}

int32_t DepthFirstHierarchyBuilder::addGroup(int32_t parent, uint32_t payload) {
    const int32_t i = push(parent, 0, payload);
    h_.aabb.emplace_back();
    h_.obb.emplace_back();
    h_.sphere.emplace_back();
    return i;
}

int32_t DepthFirstHierarchyBuilder::addLeaf(int32_t parent, std::span<const glm::vec3> points, uint32_t triangles,
                                            uint32_t payload) {
    return addLeafVolumes(parent, aabbFromPoints(points), obbFromPoints(points), sphereFromPoints(points), triangles,
                          payload);
}

int32_t DepthFirstHierarchyBuilder::addLeafBox(int32_t parent, const Aabb& box, uint32_t triangles, uint32_t payload) {
    return addLeafVolumes(parent, box, obbFromAabb(box), sphereAround(box), triangles, payload);
}

int32_t DepthFirstHierarchyBuilder::addLeafVolumes(int32_t parent, const Aabb& aabb, const Obb& obb,
                                                   const Sphere& sphere, uint32_t triangles, uint32_t payload) {
    const int32_t i = push(parent, triangles, payload);
    h_.aabb.push_back(aabb);
    h_.obb.push_back(obb);
    h_.sphere.push_back(sphere);
    return i;
}

void DepthFirstHierarchyBuilder::reserve(size_t nodes) {
    h_.parent.reserve(nodes), h_.depth.reserve(nodes), h_.nodePayload.reserve(nodes), triangles_.reserve(nodes);
    h_.aabb.reserve(nodes), h_.obb.reserve(nodes), h_.sphere.reserve(nodes);
}

int32_t DepthFirstHierarchyBuilder::push(int32_t parent, uint32_t triangles, uint32_t payload) {
    // The parent must be on the path from the root to the node added last; what lies below it on
    // that path is finished.
    if (parent == kNoParent) {
        if (!h_.parent.empty()) throw std::logic_error("DepthFirstHierarchyBuilder: a second root");
    } else {
        while (!openPath_.empty() && openPath_.back() != parent) openPath_.pop_back();
        if (openPath_.empty()) throw std::logic_error("DepthFirstHierarchyBuilder: a node out of depth-first order");
    }
    const auto i = static_cast<int32_t>(h_.parent.size());
    h_.parent.push_back(parent);
    h_.depth.push_back(parent < 0 ? 0 : static_cast<uint16_t>(h_.depth[static_cast<size_t>(parent)] + 1));
    h_.nodePayload.push_back(payload);
    triangles_.push_back(triangles);
    openPath_.push_back(i);
    return i;
}

CullHierarchy DepthFirstHierarchyBuilder::build() {
    CullHierarchy h = std::move(h_);
    h_ = CullHierarchy{};
    if (!h.parent.empty()) fitBottomUp(h, triangles_);
    std::vector<uint32_t>().swap(triangles_);
    std::vector<int32_t>().swap(openPath_);
    return h;
}

void finalizeHierarchy(CullHierarchy& h) {
    const uint32_t n = h.nodeCount();
    h.leafBegin.assign(n, 0);
    h.leafEnd.assign(n, 0);
    h.leafNode.clear();
    for (uint32_t i = 0; i < n; ++i)
        if (h.isLeaf(i)) h.leafNode.push_back(i);
    if (h.leafTriangles.size() != h.leafNode.size()) h.leafTriangles.resize(h.leafNode.size(), 0);
    // leafBegin of a node = number of leaves before it in depth-first order; leafEnd likewise at
    // its subtree end.
    std::vector<uint32_t> leavesBefore(n + 1, 0);
    for (uint32_t i = 0; i < n; ++i) leavesBefore[i + 1] = leavesBefore[i] + (h.isLeaf(i) ? 1 : 0);
    for (uint32_t i = 0; i < n; ++i) {
        h.leafBegin[i] = leavesBefore[i];
        h.leafEnd[i] = leavesBefore[h.subtreeEnd[i]];
    }
    h.leafTrianglePrefix.assign(h.leafNode.size() + 1, 0);
    for (size_t l = 0; l < h.leafNode.size(); ++l) h.leafTrianglePrefix[l + 1] = h.leafTrianglePrefix[l] + h.leafTriangles[l];
    h.maxDepth = 0;
    h.coordinateBound = 0;
    for (uint32_t i = 0; i < n; ++i) {
        h.maxDepth = std::max(h.maxDepth, h.depth[i]);
        if (isFinite(h.aabb[i]) && !h.aabb[i].empty()) h.coordinateBound = std::max(h.coordinateBound, maxAbsCoordinate(h.aabb[i]));
        if (isFinite(h.sphere[i]) && !h.sphere[i].empty())
            h.coordinateBound = std::max(h.coordinateBound, maxAbsCoordinate(aabbAround(h.sphere[i])));
        if (isFinite(h.obb[i]) && !h.obb[i].empty())
            h.coordinateBound = std::max(h.coordinateBound, maxAbsCoordinate(aabbAround(h.obb[i])));
    }
}

}  // namespace vfc
