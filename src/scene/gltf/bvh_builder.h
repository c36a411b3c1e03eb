#pragma once
// A bounding-volume hierarchy over independent items (mesh chunks placed in world space), for
// scenes whose authored hierarchy is flat or arbitrary. Top-down, splitting each node where the
// surface area heuristic is lowest: evaluated exactly over centroid-sorted items on all three
// axes for up to 2,048 items, over 32 centroid bins per axis above that (linear per node, so the
// build stays O(n log n) for millions of items). Small items may share a leaf: a range of at
// most kMaxLeafItems items with at most kMaxLeafTriangles triangles in all stays one leaf when the
// SAH finds no cheaper split, counting the two child tests a split adds as two item draws (a box
// test and one more draw command cost about the same; drawing a few triangles more is free). A
// flat file of 2 million one-triangle nodes then has 1.6 M rebuilt nodes instead of 4 M.

#include "scene/gltf/in_parallel.h"
#include "vfc/scene/scene.h"

#include <cstdint>
#include <vector>

namespace vfc {

struct BvhItem {
    Aabb aabb;  // world space, finite
    Obb obb;
    Sphere sphere;
    uint32_t triangles = 0;
    uint32_t payload = 0;  // becomes the leaf's nodePayload (the importer stores a draw item)
};

inline constexpr size_t kMaxLeafItems = 4;
inline constexpr uint32_t kMaxLeafTriangles = 64;

struct ItemBvhOptions {
    // From this many items on, the root's two subtrees are built on two threads (the same tree).
    size_t parallelMin = kParallelImportMinItems;
};

// The hierarchy over `items`: leaf l draws the payloads leafDrawItems[leafDrawBegin[l] ..
// leafDrawBegin[l + 1]); a leaf's nodePayload is its first item's payload, an inner node's
// UINT32_MAX. No items gives a single empty leaf that draws nothing, so that a hierarchy always
// has a root. `items` is freed before the inner volumes are fitted (an import's peak memory).
[[nodiscard]] SceneHierarchy buildItemBvh(std::vector<BvhItem> items, const ItemBvhOptions& options = {});

}  // namespace vfc
