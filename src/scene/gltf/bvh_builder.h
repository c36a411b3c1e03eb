#pragma once
// A bounding-volume hierarchy over independent items (mesh chunks placed in world space), for
// scenes whose authored hierarchy is flat or arbitrary. Top-down, splitting each node where the
// surface area heuristic is lowest: evaluated exactly over centroid-sorted items on all three
// axes for up to 2,048 items, over 32 centroid bins per axis above that (linear per node, so the
// build stays O(n log n) for millions of items); every item becomes one leaf.

#include "vfc/scene/cull_hierarchy.h"

#include <cstdint>
#include <span>

namespace vfc {

struct BvhItem {
    Aabb aabb;  // world space, finite
    Obb obb;
    Sphere sphere;
    uint32_t triangles = 0;
    uint32_t payload = 0;  // becomes the leaf's nodePayload (the importer stores a draw item)
};

// Inner nodes get nodePayload UINT32_MAX. No items gives a single empty leaf, so that a
// hierarchy always has a root.
[[nodiscard]] CullHierarchy buildItemBvh(std::span<const BvhItem> items);

}  // namespace vfc
