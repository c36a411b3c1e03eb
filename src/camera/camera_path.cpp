#include "camera/camera_path.h"

#include <cmath>
#include <numbers>

namespace vfc {

std::optional<std::string> keyframeError(const Keyframe& k, std::optional<double> previousT) {
    if (!std::isfinite(k.t)) return "time is not finite";
    const glm::dvec3& p = k.pose.position;
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        return "position is not finite";
    const glm::dquat& q = k.pose.orientation;
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(q.w))
        return "quaternion is not finite";
    // Below this length the direction of the quaternion is mostly rounding noise.
    if (glm::length(glm::dvec4(q.x, q.y, q.z, q.w)) < 1e-9) return "quaternion has zero length";
    if (k.fovY && !(std::isfinite(*k.fovY) && *k.fovY > 0.0 && *k.fovY < std::numbers::pi))
        return "fov_y must be between 0 and 180 degrees";
    if (previousT && !(k.t > *previousT)) return "time does not increase";
    return std::nullopt;
}

std::optional<std::string> pathError(const CameraPath& path) {
    if (path.keys.empty()) return "no keyframes";
    std::optional<double> previousT;
    for (size_t i = 0; i < path.keys.size(); ++i) {
        if (auto e = keyframeError(path.keys[i], previousT))
            return "keyframe " + std::to_string(i) + ": " + *e;
        previousT = path.keys[i].t;
    }
    return std::nullopt;
}

glm::dquat unitOrientation(const glm::dquat& q) {
    const double lenSq = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
    // A few ulps off unit length is what normalizing in double leaves anyway; renormalizing such a
    // quaternion would only flip low bits.
    if (std::fabs(lenSq - 1.0) <= 1e-14) return q;
    return q * (1.0 / std::sqrt(lenSq));
}

}  // namespace vfc
