#include "vfc/math/frustum.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace vfc {
namespace {

glm::dvec4 planeThrough(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& inside) {
    glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
    double d = -glm::dot(n, a);
    if (glm::dot(n, inside) + d > 0) n = -n, d = -d;  // outward: the inside point is negative
    return {n, d};
}

Plane toFloat(const glm::dvec4& p) { return Plane{glm::vec3(p), static_cast<float>(p.w)}; }

}  // namespace

std::optional<std::string> makeFrustum(const CameraPose& poseIn, const Projection& proj, float coordinateBound,
                                       Frustum& f) {
    if (auto e = projectionError(proj)) return e;
    if (auto e = poseError(poseIn)) return e;
    CameraPose pose = poseIn;
    pose.orientation = glm::normalize(pose.orientation);
    f.pose = pose;
    f.projection = proj;
    f.exactView = pose.viewMatrix();

    // Corners in view space, then world.
    const double n = proj.nearDist, fa = proj.farDist, s = fa / n;
    const glm::dmat4 viewToWorld = glm::inverse(f.exactView);
    for (int i = 0; i < 8; ++i) {
        const double x = (i & 1) ? proj.right : proj.left;
        const double y = (i & 2) ? proj.top : proj.bottom;
        const double k = (i & 4) ? s : 1.0;
        f.exactCorners[i] = glm::dvec3(viewToWorld * glm::dvec4(x * k, y * k, -n * k, 1.0));
    }
    const auto& c = f.exactCorners;
    glm::dvec3 inside{0.0};
    for (const auto& p : c) inside += p * 0.125;
    const glm::dvec3 eye = pose.position;
    // Side planes pass through the eye (exactly, in real arithmetic) and two near corners.
    f.exactPlanes[kLeft] = planeThrough(eye, c[0], c[2], inside);
    f.exactPlanes[kRight] = planeThrough(eye, c[1], c[3], inside);
    f.exactPlanes[kBottom] = planeThrough(eye, c[0], c[1], inside);
    f.exactPlanes[kTop] = planeThrough(eye, c[2], c[3], inside);
    const glm::dvec3 fwd = pose.forward();
    f.exactPlanes[kNear] = glm::dvec4(-fwd, glm::dot(fwd, c[0]));
    f.exactPlanes[kFar] = glm::dvec4(fwd, -glm::dot(fwd, c[4]));

    // Rounding slack: every plane evaluation below is a handful of float operations on values
    // bounded by M; their error is a few ulps of M. 32 ulps leaves a wide safety factor.
    const double bound = std::max<double>(0.0, std::isfinite(coordinateBound) ? coordinateBound : 0.0);
    const double magnitude = 2.0 * std::sqrt(3.0) * bound + glm::length(eye) + fa;
    f.slack = static_cast<float>(32.0 * FLT_EPSILON * magnitude);
    f.coordinateBound = static_cast<float>(bound);
    for (int i = 0; i < kPlaneCount; ++i) f.planes[i] = toFloat(f.exactPlanes[i]);
    return std::nullopt;
}

}  // namespace vfc
