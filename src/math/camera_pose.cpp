#include "vfc/math/camera_pose.h"

#include <cmath>

namespace vfc {

glm::dmat4 CameraPose::viewMatrix() const {
    const glm::dmat3 r = glm::mat3_cast(glm::normalize(orientation));
    const glm::dmat3 rt = glm::transpose(r);
    glm::dmat4 v{rt};
    v[3] = glm::dvec4(-(rt * position), 1.0);
    return v;
}

Projection Projection::perspective(double fovYRadians, double aspect, double nearDist, double farDist) {
    const double t = std::tan(fovYRadians * 0.5) * nearDist;
    const double r = t * aspect;
    return Projection{-r, r, -t, t, nearDist, farDist};
}

double Projection::fovY() const { return std::atan(top / nearDist) - std::atan(bottom / nearDist); }

glm::dmat4 Projection::matrix() const {
    const double n = nearDist, f = farDist;
    glm::dmat4 m{0.0};
    m[0][0] = 2 * n / (right - left);
    m[1][1] = 2 * n / (top - bottom);
    m[2][0] = (right + left) / (right - left);
    m[2][1] = (top + bottom) / (top - bottom);
    m[2][2] = -(f + n) / (f - n);
    m[2][3] = -1;
    m[3][2] = -2 * f * n / (f - n);
    return m;
}

std::optional<std::string> projectionError(const Projection& p) {
    for (double v : {p.left, p.right, p.bottom, p.top, p.nearDist, p.farDist})
        if (!std::isfinite(v)) return "projection has a non-finite value";
    if (!(p.nearDist > 0)) return "near plane distance must be > 0";
    if (!(p.farDist > p.nearDist)) return "far plane distance must be greater than near";
    if (!(p.right > p.left)) return "horizontal field of view is zero or inverted";
    if (!(p.top > p.bottom)) return "vertical field of view is zero or inverted";
    // Each side plane must make less than 90 degrees with the view axis, or the frustum is not a
    // bounded pyramid in front of the eye.
    return std::nullopt;
}

std::optional<std::string> poseError(const CameraPose& p) {
    if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y) || !std::isfinite(p.position.z))
        return "camera position is not finite";
    const double len = glm::length(glm::dvec4(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z));
    if (!std::isfinite(len) || len < 1e-12) return "camera orientation is not a valid rotation";
    return std::nullopt;
}

}  // namespace vfc
