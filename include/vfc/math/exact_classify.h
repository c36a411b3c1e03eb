#pragma once
// Exact double-precision classification of a bounding volume against a frustum: the reference
// every culler is tested against, and the ground truth for counting false positives.
//
// OUTSIDE: the closed volume and the closed frustum are disjoint. INSIDE: the volume lies in the
// frustum. INTERSECTING otherwise. An empty, NaN or inf volume is INTERSECTING: never culled.

#include "vfc/math/bounds.h"
#include "vfc/math/frustum.h"

namespace vfc {

enum class Classification : uint8_t { Outside = 0, Inside = 1, Intersecting = 2 };

[[nodiscard]] const char* toString(Classification c);

// Separating-axis test over the frustum face normals, box axes and edge cross products.
[[nodiscard]] Classification classifyExact(const Frustum& f, const Aabb& box);
[[nodiscard]] Classification classifyExact(const Frustum& f, const Obb& box);
// Exact Euclidean distance from the centre to the frustum polyhedron.
[[nodiscard]] Classification classifyExact(const Frustum& f, const Sphere& sphere);

// Distance from a point to the (solid) frustum; 0 inside.
[[nodiscard]] double distanceToFrustum(const Frustum& f, const glm::dvec3& p);

}  // namespace vfc
