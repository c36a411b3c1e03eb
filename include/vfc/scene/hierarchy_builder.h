#pragma once
// Builds a CullHierarchy from a tree given in any order: leaves carry their geometry's points (or
// a box), inner nodes get volumes that enclose their children. Used by the scene generators, the
// glTF importer and tests.

#include "vfc/scene/cull_hierarchy.h"

#include <span>

namespace vfc {

class HierarchyBuilder {
public:
    static constexpr int32_t kNoParent = -1;

    // An inner node (its volumes are computed from its children). Returns its handle.
    int32_t addGroup(int32_t parent, uint32_t payload = 0);
    // A leaf whose volumes are fitted to `points` (world space): tight AABB, PCA OBB and Ritter
    // sphere. Empty `points` gives an empty leaf, which is never culled.
    int32_t addLeaf(int32_t parent, std::span<const glm::vec3> points, uint32_t triangles, uint32_t payload = 0);
    // A leaf whose geometry is exactly the box `box` (OBB = the box, sphere = circumscribed).
    int32_t addLeafBox(int32_t parent, const Aabb& box, uint32_t triangles, uint32_t payload = 0);
    // A leaf with explicit volumes; the caller guarantees each encloses the geometry.
    int32_t addLeafVolumes(int32_t parent, const Aabb& aabb, const Obb& obb, const Sphere& sphere, uint32_t triangles,
                           uint32_t payload = 0);

    [[nodiscard]] size_t size() const { return nodes_.size(); }
    // Room for `nodes` nodes in all, so that a large tree is not copied while it grows.
    void reserve(size_t nodes) { nodes_.reserve(nodes); }

    // Lays the tree out depth-first (children in insertion order) and computes the inner volumes.
    // Requires exactly one root (handle 0's tree); groups without children become empty leaves.
    [[nodiscard]] CullHierarchy build() const;

private:
    struct Node {
        int32_t parent;
        bool leaf;
        uint32_t triangles;
        uint32_t payload;
        Aabb aabb;
        Obb obb;
        Sphere sphere;
    };
    std::vector<Node> nodes_;
};

// The same hierarchy as HierarchyBuilder's, bit for bit, for trees whose nodes arrive in
// depth-first order (each node's parent is the node added last or one of its ancestors: the order
// a walk of the source tree produces). It writes the hierarchy's arrays as the nodes come, with no
// table of handles to lay out and copy afterwards: the glTF importer's two hierarchies of millions
// of nodes (docs/benchmarks.md, "Large glTF files"). Handles are the nodes' depth-first positions.
// A parent that breaks the order throws std::logic_error.
class DepthFirstHierarchyBuilder {
public:
    static constexpr int32_t kNoParent = HierarchyBuilder::kNoParent;

    int32_t addGroup(int32_t parent, uint32_t payload = 0);
    int32_t addLeaf(int32_t parent, std::span<const glm::vec3> points, uint32_t triangles, uint32_t payload = 0);
    int32_t addLeafBox(int32_t parent, const Aabb& box, uint32_t triangles, uint32_t payload = 0);
    int32_t addLeafVolumes(int32_t parent, const Aabb& aabb, const Obb& obb, const Sphere& sphere, uint32_t triangles,
                           uint32_t payload = 0);

    // Adds the tree `subtree` holds (built on its own, e.g. on another thread) as a child of
    // `parent`, as if its nodes had been added here one by one; `subtree` is empty afterwards.
    void appendSubtree(int32_t parent, DepthFirstHierarchyBuilder&& subtree);

    [[nodiscard]] size_t size() const { return h_.parent.size(); }
    void reserve(size_t nodes);

    // Computes the inner volumes and the leaf tables; the builder is empty afterwards.
    [[nodiscard]] CullHierarchy build();

private:
    int32_t push(int32_t parent, uint32_t triangles, uint32_t payload);

    CullHierarchy h_;                // parent, depth, payload and the leaves' volumes so far
    std::vector<uint32_t> triangles_;  // per node (0 for groups)
    std::vector<int32_t> openPath_;    // the root ... the node added last
};

// A node's three volumes.
struct BoundingVolumes {
    Aabb aabb;
    Obb obb;
    Sphere sphere;
};

// The volumes around `parts`, computed as an inner node's are around its children's: the AABB
// union, the merged sphere and the smallest of three OBBs fitted to the parts' OBB corners. Any
// part that is not finite makes all three NaN (where its geometry is cannot be known).
[[nodiscard]] BoundingVolumes enclose(std::span<const BoundingVolumes> parts);

// Fills leafBegin/leafEnd, leafNode, triangle prefixes, maxDepth and coordinateBound from the
// topology and volumes already in `h` (used by build() and by generators that write arrays
// directly).
void finalizeHierarchy(CullHierarchy& h);

}  // namespace vfc
