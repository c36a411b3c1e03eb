#include "occlusion/box_depth_bound.h"

#include <algorithm>
#include <cmath>

#include <glm/matrix.hpp>

namespace vfc {

DepthBoundView DepthBoundView::of(const glm::dmat4& viewProjection, int width, int height) {
    DepthBoundView v;
    v.viewProjection = viewProjection;
    v.inverseViewProjection = glm::inverse(viewProjection);
    // The eye maps to clip (0, 0, z, 0): it is the direction (0, 0, 1, 0) taken back to world space.
    const glm::dvec4 e = v.inverseViewProjection[2];
    v.eye = glm::dvec3(e) / e.w;
    v.width = width;
    v.height = height;
    return v;
}

BoxDepthBound::BoxDepthBound(const Aabb& grown, const DepthBoundView& view, double sampleSpread)
    : spread_(sampleSpread) {
    const glm::dmat4& m = view.inverseViewProjection;
    const glm::dvec3 lo(grown.min), hi(grown.max);
    farthest_ = 0.0;
    for (int k = 0; k < 8; ++k) {
        const glm::dvec4 clip = view.viewProjection * glm::dvec4(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z, 1.0);
        farthest_ = std::max(farthest_, clip.z / clip.w * 0.5 + 0.5);  // the box lies in front of the eye
    }
    for (int axis = 0; axis < 3; ++axis) {
        // The face that faces the eye along this axis, if the eye is outside the box's slab.
        double value;
        if (view.eye[axis] < lo[axis]) value = lo[axis];
        else if (view.eye[axis] > hi[axis]) value = hi[axis];
        else continue;
        // A clip point (x, y, z, 1) lies on the plane world[axis] = value when
        // (m row axis - value * m row w) . (x, y, z, 1) = 0: solve for NDC z, affine in NDC x, y.
        const double alpha = m[0][axis] - value * m[0][3];
        const double beta = m[1][axis] - value * m[1][3];
        const double gamma = m[2][axis] - value * m[2][3];
        const double delta = m[3][axis] - value * m[3][3];
        // gamma is 0 only for a plane through the eye, which is no front face; nearly so, the
        // plane is seen edge on and its depth is steep and badly conditioned: leave it out.
        if (!(std::abs(gamma) > 1e-9 * (std::abs(alpha) + std::abs(beta) + std::abs(delta)))) continue;
        // NDC z = -(alpha x_n + beta y_n + delta) / gamma, x_n = 2 x / width - 1 (window x), and
        // window depth = (z + 1) / 2.
        const double ax = -alpha / gamma, by = -beta / gamma, cz = -delta / gamma;
        Plane& p = planes_[static_cast<size_t>(planeCount_++)];
        p.a = 0.5 * ax * 2.0 / view.width;
        p.b = 0.5 * by * 2.0 / view.height;
        p.c = 0.5 * (cz - ax - by) + 0.5;
    }
}

double BoxDepthBound::lowerBound(int x0, int y0, int x1, int y1) const {
    // Fragments sample pixel centres; one may lie up to spread_ from the exact projection.
    const double lx = x0 + 0.5 - spread_, hx = x1 + 0.5 + spread_;
    const double ly = y0 + 0.5 - spread_, hy = y1 + 0.5 + spread_;
    double bound = 0.0;
    for (int i = 0; i < planeCount_; ++i) {
        const Plane& p = planes_[static_cast<size_t>(i)];
        const double d = p.c + std::min(p.a * lx, p.a * hx) + std::min(p.b * ly, p.b * hy);
        bound = std::max(bound, d);
    }
    return std::min(bound, farthest_);
}

}  // namespace vfc
