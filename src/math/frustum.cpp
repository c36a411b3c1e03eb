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
    const glm::dvec3 eye = pose.position;
    // Side planes pass through the eye and two near corners. Their normals come from view space,
    // where the eye is the origin and the corners are (l|r, b|t, -n), then rotate to world: from
    // world-space corners, whose differences from an eye 10^7 m out keep few of a near corner's
    // 10^-4 m of digits, a normal was off by 10^-5 and its plane by hundreds of metres at the far
    // end, more than the slack (docs/culling.md, "What every culler guarantees").
    const glm::dmat3 viewToWorldRotation(viewToWorld);
    auto sidePlane = [&](int a, int b) {
        const glm::dvec3 pa((a & 1) ? proj.right : proj.left, (a & 2) ? proj.top : proj.bottom, -n);
        const glm::dvec3 pb((b & 1) ? proj.right : proj.left, (b & 2) ? proj.top : proj.bottom, -n);
        const glm::dvec3 insideView(0.5 * (proj.left + proj.right), 0.5 * (proj.bottom + proj.top), -n);
        const glm::dvec4 v = planeThrough(glm::dvec3(0.0), pa, pb, insideView);
        const glm::dvec3 normal = glm::normalize(viewToWorldRotation * glm::dvec3(v));
        return glm::dvec4(normal, -glm::dot(normal, eye));
    };
    f.exactPlanes[kLeft] = sidePlane(0, 2);
    f.exactPlanes[kRight] = sidePlane(1, 3);
    f.exactPlanes[kBottom] = sidePlane(0, 1);
    f.exactPlanes[kTop] = sidePlane(2, 3);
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
