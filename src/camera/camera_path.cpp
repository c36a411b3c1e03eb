#include "camera/camera_path.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vfc {

namespace {

// The largest magnitude of q's components: dividing by it first keeps the sum of squares from
// overflowing (or underflowing) however long q is.
double largestComponent(const glm::dquat& q) {
    return std::max(std::max(std::fabs(q.x), std::fabs(q.y)), std::max(std::fabs(q.z), std::fabs(q.w)));
}

}  // namespace

std::optional<std::string> keyframeError(const Keyframe& k, std::optional<double> previousT,
                                         std::optional<double> firstT) {
    if (!std::isfinite(k.t)) return "time is not finite";
    const glm::dvec3& p = k.pose.position;
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        return "position is not finite";
    const glm::dquat& q = k.pose.orientation;
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(q.w))
        return "quaternion is not finite";
    // Below this length the direction of the quaternion is mostly rounding noise.
    const double scale = largestComponent(q);
    if (scale == 0.0 || scale * glm::length(glm::dvec4(q.x, q.y, q.z, q.w) / scale) < 1e-9)
        return "quaternion has zero length";
    if (k.fovY && !(std::isfinite(*k.fovY) && *k.fovY > 0.0 && *k.fovY < std::numbers::pi))
        return "fov_y must be between 0 and 180 degrees";
    if (previousT && !(k.t > *previousT)) return "time does not increase";
    if (firstT && !std::isfinite(k.t - *firstT)) return "time is too far from the first keyframe's (the duration is not finite)";
    return std::nullopt;
}

std::optional<std::string> stepError(const Keyframe& previous, const Keyframe& k) {
    const glm::dvec3 d = k.pose.position - previous.pose.position;
    if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z))
        return "position is too far from the previous keyframe's (the step is not finite)";
    return std::nullopt;
}

std::optional<std::string> pathError(const CameraPath& path) {
    if (path.keys.empty()) return "no keyframes";
    std::optional<double> previousT;
    for (size_t i = 0; i < path.keys.size(); ++i) {
        if (auto e = keyframeError(path.keys[i], previousT, i == 0 ? std::nullopt : std::optional(path.keys[0].t)))
            return "keyframe " + std::to_string(i) + ": " + *e;
        if (i > 0)
            if (auto e = stepError(path.keys[i - 1], path.keys[i])) return "keyframe " + std::to_string(i) + ": " + *e;
        previousT = path.keys[i].t;
    }
    return std::nullopt;
}

glm::dquat unitOrientation(const glm::dquat& q) {
    const double lenSq = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
    // A few ulps off unit length is what normalizing in double leaves anyway; renormalizing such a
    // quaternion would only flip low bits.
    if (std::fabs(lenSq - 1.0) <= 1e-14) return q;
    if (std::isfinite(lenSq) && lenSq > 1e-200) return q * (1.0 / std::sqrt(lenSq));
    const glm::dquat s = q * (1.0 / largestComponent(q));
    return s * (1.0 / std::sqrt(s.x * s.x + s.y * s.y + s.z * s.z + s.w * s.w));
}

}  // namespace vfc
