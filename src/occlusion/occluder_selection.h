#pragma once
// Occluders for a frame without history (the first after a change): the candidate leaves that
// cover the most pixels, by their boxes' screen rectangles. Any subset of the frustum's leaves is
// a valid set of occluders (docs/occlusion.md, "Why it is exact"); large ones near the eye hide
// the most, so a few hundred of them let the first frame cull instead of drawing everything.
// GL-free.

#include <cstdint>
#include <glm/mat4x4.hpp>

#include "vfc/scene/cull_hierarchy.h"
#include "vfc/scene/visible_set.h"

namespace vfc {

// At most `count` leaves of `candidates`, those with the largest bounded screen rectangles in a
// width x height view (ties: the lower leaf ordinal), ascending.
[[nodiscard]] VisibleSet largestOnScreen(const CullHierarchy& h, const VisibleSet& candidates,
                                         const glm::dmat4& viewProjection, int width, int height, size_t count);

}  // namespace vfc
