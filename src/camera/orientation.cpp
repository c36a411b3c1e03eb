#include "camera/orientation.h"

#include <algorithm>
#include <cmath>

namespace vfc {

glm::dquat orientationFromYawPitch(double yaw, double pitch) {
    return glm::normalize(glm::angleAxis(yaw, kWorldUp) *
                          glm::angleAxis(pitch, glm::dvec3(1, 0, 0)));
}

double yawTowards(const glm::dvec3& d) {
    return std::atan2(-d.x, -d.z);
}

YawPitch yawPitchOf(const glm::dquat& q) {
    const glm::dvec3 f = q * glm::dvec3(0, 0, -1);
    const double pitch = std::asin(std::clamp(f.y, -1.0, 1.0));
    const double horizontal = std::hypot(f.x, f.z);
    // Looking (almost) straight up or down the forward vector has no useful heading, but the up
    // vector (or its opposite) then points where the camera's top edge faces.
    if (horizontal < 1e-9) {
        const glm::dvec3 u = q * glm::dvec3(0, 1, 0);
        return {f.y > 0 ? yawTowards(u) : yawTowards(-u), pitch};
    }
    return {yawTowards(f), pitch};
}

glm::dquat slerpShortest(const glm::dquat& a, const glm::dquat& b, double u) {
    if (a == b || u <= 0.0) return a;
    if (u >= 1.0) return b;
    glm::dquat rel = glm::conjugate(a) * b;
    if (rel.w < 0) rel = -rel;
    const glm::dvec3 v(rel.x, rel.y, rel.z);
    const double s = glm::length(v);
    if (s < 1e-300) return a;
    const double angle = 2.0 * std::atan2(s, rel.w);
    return glm::normalize(a * glm::angleAxis(angle * u, v / s));
}

double rotationAngle(const glm::dquat& a, const glm::dquat& b) {
    glm::dquat rel = glm::conjugate(a) * b;
    if (rel.w < 0) rel = -rel;
    return 2.0 * std::atan2(glm::length(glm::dvec3(rel.x, rel.y, rel.z)), rel.w);
}

}  // namespace vfc
