#include "vfc/scene/hierarchy_builder.h"

#include "math/point_set_fit.h"
#include "scene/huge_pages.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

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

float volume(const Obb& b) { return b.half.x * b.half.y * b.half.z; }

// The parent OBB must contain the child OBBs: it is fitted to their corners, as the smallest of
// three boxes: the principal axes of the corners, the world axes, and the axes of the largest
// child. The last keeps a deep chain of nested groups from growing: boxing a rotated box in
// other axes grows it by up to sqrt(3), level after level (a 3,000-deep chain reached 1e24),
// while the largest child's own axes add only what the other children stick out.
template <class EachCorner>
Obb smallestParentObb(const EachCorner& childCorners, const Obb* largestChild) {
    Obb best = point_fit::obbOf(childCorners);
    auto consider = [&](const Obb& candidate) {
        if (!candidate.empty() && (best.empty() || volume(candidate) < volume(best))) best = candidate;
    };
    consider(obbFromAabb(point_fit::aabbOf(childCorners)));
    if (largestChild) consider(point_fit::obbWithAxesOf(childCorners, largestChild->axes));
    return best;
}

// Whether a child's volumes take part in its parent's (a non-finite one poisons the parent, an
// empty one adds nothing).
bool finiteVolumes(const Aabb& a, const Obb& o, const Sphere& s) { return isFinite(a) && isFinite(s) && isFinite(o); }

// The volumes around parts, as an inner node's around its children's: the AABB union, the merged
// sphere and the smallest of three OBBs fitted to the parts' OBB corners; all three NaN when a
// part is not finite. eachPart(f) calls f(aabb, obb, sphere) for every part, the same references
// each time (it is called twice). Up to kCopiedCornersMax parts the corners are copied into
// `points` once; above, the fits walk the parts again instead (a flat file's root has millions of
// children), with the same result.
template <class EachPart>
BoundingVolumes encloseParts(const EachPart& eachPart, std::vector<glm::vec3>& points) {
    constexpr size_t kCopiedCornersMax = 4096;
    BoundingVolumes out;
    const Obb* largestPart = nullptr;
    bool poisoned = false;
    size_t parts = 0;
    eachPart([&](const Aabb& a, const Obb& o, const Sphere& s) {
        ++parts;
        if (!finiteVolumes(a, o, s)) {
            poisoned = true;
            return;
        }
        out.aabb.expand(a);
        out.sphere = merge(out.sphere, s);
        if (!o.empty() && (!largestPart || volume(o) > volume(*largestPart))) largestPart = &o;
    });
    // Unless a part poisoned the result, every part is finite: only then is the check worth its
    // cost (the fits walk a wide node's parts about eight times).
    auto corners = [&](const auto& f) {
        eachPart([&](const Aabb& a, const Obb& o, const Sphere& s) {
            if (o.empty() || (poisoned && !finiteVolumes(a, o, s))) return;
            for (int k = 0; k < 8; ++k) f(o.corner(k));
        });
    };
    if (parts <= kCopiedCornersMax) {  // most nodes: a few children, corners copied once
        points.clear();
        points.reserve(8 * parts);
        corners([&](const glm::vec3& p) { points.push_back(p); });
        out.obb = smallestParentObb(point_fit::each(points), largestPart);
    } else {
        out.obb = smallestParentObb(corners, largestPart);
    }
    if (poisoned) poison(out.aabb, out.obb, out.sphere);
    return out;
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
        // Children of `pos` are the nodes at pos + 1, then at each child's subtree end; the last
        // one's subtree ends pos's.
        uint32_t end = first;
        const auto eachChild = [&h, &end, pos, first, n](const auto& f) {
            for (uint32_t c = first; c < n && h.parent[c] == pos; c = h.subtreeEnd[c]) {
                end = h.subtreeEnd[c];
                f(h.aabb[c], h.obb[c], h.sphere[c]);
            }
        };
        const BoundingVolumes v = encloseParts(eachChild, points);
        h.subtreeEnd[pos] = end;
        h.aabb[pos] = v.aabb;
        h.obb[pos] = v.obb;
        h.sphere[pos] = v.sphere;
    }
    h.leafTriangles.clear();
    for (uint32_t pos = 0; pos < n; ++pos)
        if (h.subtreeEnd[pos] == pos + 1) h.leafTriangles.push_back(triangles[pos]);
    finalizeHierarchy(h);
}

}  // namespace

BoundingVolumes enclose(std::span<const BoundingVolumes> parts) {
    std::vector<glm::vec3> points;
    return encloseParts(
        [parts](const auto& f) {
            for (const BoundingVolumes& p : parts) f(p.aabb, p.obb, p.sphere);
        },
        points);
}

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
        h.depth[pos] = parentPos < 0 ? 0 : static_cast<uint32_t>(h.depth[parentPos] + 1);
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

void DepthFirstHierarchyBuilder::appendSubtree(int32_t parent, DepthFirstHierarchyBuilder&& subtree) {
    CullHierarchy& sub = subtree.h_;
    if (sub.parent.empty()) return;
    // Checks `parent` like an added node would, and opens the path to it.
    const int32_t root = push(parent, subtree.triangles_[0], sub.nodePayload[0]);
    h_.aabb.push_back(sub.aabb[0]), h_.obb.push_back(sub.obb[0]), h_.sphere.push_back(sub.sphere[0]);
    const auto offset = static_cast<int32_t>(root);
    const auto depthOffset = h_.depth[static_cast<size_t>(root)];
    for (size_t i = 1; i < sub.parent.size(); ++i) {
        h_.parent.push_back(sub.parent[i] + offset);
        h_.depth.push_back(static_cast<uint32_t>(sub.depth[i] + depthOffset));
    }
    std::vector<int32_t>().swap(sub.parent);
    std::vector<uint32_t>().swap(sub.depth);
    // One array at a time, each freed once copied: the copy costs one array's memory at most.
    auto append = [](auto& to, auto& from) {
        to.insert(to.end(), from.begin() + 1, from.end());
        std::remove_reference_t<decltype(from)>().swap(from);
    };
    append(h_.nodePayload, sub.nodePayload), append(triangles_, subtree.triangles_);
    append(h_.aabb, sub.aabb), append(h_.obb, sub.obb), append(h_.sphere, sub.sphere);
    openPath_.pop_back();  // the subtree's root, pushed above: its own open path follows
    for (const int32_t node : subtree.openPath_) openPath_.push_back(node + offset);
    subtree = DepthFirstHierarchyBuilder{};
}

void DepthFirstHierarchyBuilder::reserve(size_t nodes) {
    auto room = [nodes](auto& v) {
        v.reserve(nodes);
        adviseHugePages(v);
    };
    room(h_.parent), room(h_.depth), room(h_.nodePayload), room(triangles_);
    room(h_.aabb), room(h_.obb), room(h_.sphere);
}

int32_t DepthFirstHierarchyBuilder::push(int32_t parent, uint32_t triangles, uint32_t payload) {
    // The parent must be on the path from the root to the node added last; what lies below it on
    // that path is finished.
    if (parent == kNoParent) {
        if (!h_.parent.empty()) throw std::logic_error("DepthFirstHierarchyBuilder: a second root");
    } else {
        const auto at = std::find(openPath_.rbegin(), openPath_.rend(), parent);
        if (at == openPath_.rend()) throw std::logic_error("DepthFirstHierarchyBuilder: a node out of depth-first order");
        openPath_.erase(at.base(), openPath_.end());  // a refused node leaves the builder as it was
    }
    const auto i = static_cast<int32_t>(h_.parent.size());
    h_.parent.push_back(parent);
    h_.depth.push_back(parent < 0 ? 0 : static_cast<uint32_t>(h_.depth[static_cast<size_t>(parent)] + 1));
    h_.nodePayload.push_back(payload);
    triangles_.push_back(triangles);
    openPath_.push_back(i);
    return i;
}

CullHierarchy DepthFirstHierarchyBuilder::build() {
    CullHierarchy h = std::move(h_);
    h_ = CullHierarchy{};
    // A reserve() for the most nodes the caller could add (an item BVH whose small items share
    // leaves uses about 40 % of it) leaves the rest allocated: give it back, one array at a time.
    auto fit = [](auto& v) {
        if (v.capacity() > v.size() + v.size() / 4) v.shrink_to_fit();
    };
    fit(h.parent), fit(h.depth), fit(h.nodePayload), fit(h.aabb), fit(h.obb), fit(h.sphere);
    if (!h.parent.empty()) fitBottomUp(h, triangles_);
    std::vector<uint32_t>().swap(triangles_);
    std::vector<int32_t>().swap(openPath_);
    return h;
}

void finalizeHierarchy(CullHierarchy& h) {
    const uint32_t n = h.nodeCount();
    for (auto* v : {&h.leafBegin, &h.leafEnd}) {
        v->clear();
        v->reserve(n);
        adviseHugePages(*v);
    }
    h.leafBegin.assign(n, 0);
    h.leafEnd.assign(n, 0);
    h.leafNode.clear();
    h.leafNode.reserve(h.leafTriangles.size());
    adviseHugePages(h.leafNode);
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
        // Non-finite and empty volumes count 0 (largestAbsCoordinate).
        h.coordinateBound = std::max({h.coordinateBound, largestAbsCoordinate(h.aabb[i]),
                                      largestAbsCoordinate(aabbAround(h.sphere[i])),
                                      largestAbsCoordinate(aabbAround(h.obb[i]))});
    }
}

}  // namespace vfc
