#pragma once
// simd-aabb's walk of the whole hierarchy, without counters: one compiled function that every
// culler walking with the centre/extent test calls (simd-aabb, and frontier-aabb on the frames
// where it keeps no cut). A copy of the same loop inlined into each culler was compiled into
// different code per binary, 5-15 % apart on factory (docs/culling.md "The temporal frontier").

#include "cull/center_extent.h"
#include "cull/traversal.h"

namespace vfc {

void walkCenterExtent(HotTopology& topology, const CenterExtentData& data, const PlaneLanes& lanes,
                      VisibleSet& out);

}  // namespace vfc
