#include "camera/frame_bounds.h"

#include <algorithm>
#include <cmath>

namespace vfc {

FramedView frameBounds(const glm::dvec3& boxMin, const glm::dvec3& boxMax,
                       const glm::dquat& orientation, double fovY, double aspect) {
    const glm::dvec3 center = 0.5 * (boxMin + boxMax);
    const double radius = std::max(0.5 * glm::length(boxMax - boxMin), 1e-3);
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

}  // namespace vfc
