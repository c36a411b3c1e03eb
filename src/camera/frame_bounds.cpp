#include "camera/frame_bounds.h"

#include <algorithm>
#include <cmath>

namespace vfc {

FramedView frameSphere(const glm::dvec3& center, double sphereRadius, const glm::dquat& orientation, double fovY,
                       double aspect) {
    // A point (or a degenerate volume) still needs a finite distance to be looked at from.
    const double radius = sphereRadius > 0.0 ? sphereRadius : 1e-3;
    // The sphere touches the narrower pair of side planes at distance radius / sin(half angle).
    const double halfY = 0.5 * fovY;
    const double halfX = std::atan(std::tan(halfY) * aspect);
    const double half = std::min(halfX, halfY);
    const double margin = 1.05;
    FramedView v;
    v.distance = margin * radius / std::sin(half);
    v.pose.orientation = glm::normalize(orientation);
    v.pose.position = center - v.pose.forward() * v.distance;
    // Half the gap in front of the sphere for near (depth precision is set by near), some slack
    // behind it for far.
    v.nearDist = std::max(0.5 * (v.distance - radius), 1e-4 * v.distance);
    v.farDist = 1.5 * (v.distance + radius);
    return v;
}

FramedView frameBounds(const glm::dvec3& boxMin, const glm::dvec3& boxMax,
                       const glm::dquat& orientation, double fovY, double aspect) {
    return frameSphere(0.5 * (boxMin + boxMax), 0.5 * glm::length(boxMax - boxMin), orientation, fovY, aspect);
}

}  // namespace vfc
