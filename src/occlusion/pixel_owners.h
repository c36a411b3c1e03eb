#pragma once
// Which leaves own a pixel of an occluder depth pass: the pass records, per pixel, the draw item
// whose fragment won the depth test (DepthPass with DepthAndItemIds); this maps those items to the
// leaves of a hierarchy. A leaf that owns a pixel of the depth is one whose own fragments the
// depth holds, so that depth cannot be trusted to prove it hidden (a fragment snapped onto a pixel
// centre can lie in front of its leaf's box); the hierarchical test keeps such leaves untested
// (docs/occlusion.md, "Why it is exact"). GL-free.

#include <cstdint>
#include <span>
#include <vector>

#include "vfc/scene/scene.h"
#include "vfc/scene/visible_set.h"

namespace vfc {

class PixelOwners {
public:
    // Maps the draw items of `h` (of a scene with `drawItemCount` items) to its leaves; again only
    // when `h` is another hierarchy than last time (or after forget()).
    void bind(const SceneHierarchy& h, size_t drawItemCount);
    // Drops the mapping (the scene or its hierarchies changed).
    void forget();
    // From `ids` (per pixel: a draw item + 1, 0 for nothing; any order), the leaves of the bound
    // hierarchy that own at least one pixel, as sorted ranges into `out`. An id that names no item
    // of the hierarchy is ignored.
    void collect(std::span<const uint32_t> ids, VisibleSet& out);

private:
    const SceneHierarchy* bound_ = nullptr;
    // By id (item + 1): the leaves that draw the item, leavesOfId_[idBegin_[id], idBegin_[id + 1]).
    // Usually one; every one is marked, since the depth may hold any of their fragments.
    std::vector<uint32_t> idBegin_, leavesOfId_;
    std::vector<uint64_t> owned_;  // one bit per leaf, reused from frame to frame
};

}  // namespace vfc
