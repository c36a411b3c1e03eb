#include "vfc/math/bounds.h"

#include "math/point_set_fit.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace vfc {
namespace {

using point_fit::boxOverRange;
using point_fit::finite3;
using point_fit::maxAbs;
using point_fit::roundingPad;

// Geometry with a non-finite vertex has no known extent: its volumes are NaN, never culled.
bool allFinite(std::span<const glm::vec3> points) {
    for (const glm::vec3& p : points)
        if (!finite3(p)) return false;
    return true;
}

}  // namespace

glm::vec3 Obb::corner(int i) const {
    const glm::vec3 s{(i & 1) ? 1.0f : -1.0f, (i & 2) ? 1.0f : -1.0f, (i & 4) ? 1.0f : -1.0f};
    return center + axes[0] * (s.x * half.x) + axes[1] * (s.y * half.y) + axes[2] * (s.z * half.z);
}

bool isFinite(const Aabb& b) { return finite3(b.min) && finite3(b.max); }
bool isFinite(const Obb& b) {
    return finite3(b.center) && finite3(b.half) && finite3(b.axes[0]) && finite3(b.axes[1]) && finite3(b.axes[2]);
}
bool isFinite(const Sphere& s) { return finite3(s.center) && std::isfinite(s.radius); }

Aabb aabbFromPoints(std::span<const glm::vec3> points) { return point_fit::aabbOf(point_fit::each(points)); }

Sphere sphereFromPoints(std::span<const glm::vec3> points) {
    if (points.empty()) return {};
    if (!allFinite(points)) return Sphere{glm::vec3(NAN), NAN};
    // Ritter: start from the two points farthest apart along a sweep, then grow to cover all.
    auto farthestFrom = [&](const glm::vec3& q) {
        size_t best = 0;
        double bestD = -1;
        for (size_t i = 0; i < points.size(); ++i) {
            const glm::dvec3 d = glm::dvec3(points[i]) - glm::dvec3(q);
            const double dd = glm::dot(d, d);
            if (dd > bestD) bestD = dd, best = i;
        }
        return points[best];
    };
    const glm::vec3 a = farthestFrom(points[0]);
    const glm::vec3 b = farthestFrom(a);
    glm::dvec3 c = (glm::dvec3(a) + glm::dvec3(b)) * 0.5;
    double r = glm::length(glm::dvec3(b) - glm::dvec3(a)) * 0.5;
    for (const glm::vec3& p : points) {
        const double d = glm::length(glm::dvec3(p) - c);
        if (d > r) {
            const double newR = (r + d) * 0.5;
            c += (glm::dvec3(p) - c) * ((newR - r) / d);
            r = newR;
        }
    }
    // Exact final pass in double guarantees coverage despite the incremental updates.
    double rMax = 0;
    for (const glm::vec3& p : points) rMax = std::max(rMax, glm::length(glm::dvec3(p) - c));
    Sphere s{glm::vec3(c), 0.0f};
    const float magnitude = maxAbs(s.center) + static_cast<float>(rMax);
    s.radius = static_cast<float>(rMax) + roundingPad(magnitude);
    return s;
}

Obb obbFromPoints(std::span<const glm::vec3> points) { return point_fit::obbOf(point_fit::each(points)); }

Obb obbFromPointsWithAxes(std::span<const glm::vec3> points, const glm::mat3& axes) {
    return point_fit::obbWithAxesOf(point_fit::each(points), axes);
}

Obb obbFromAabb(const Aabb& b) {
    if (b.empty()) return {};
    return Obb{b.center(), glm::mat3(1.0f), b.extent() + glm::vec3(roundingPad(maxAbs(b.max) + maxAbs(b.min)))};
}

Sphere sphereAround(const Aabb& b) {
    if (b.empty()) return {};
    const glm::vec3 c = b.center();
    const float r = glm::length(b.extent());
    return Sphere{c, r + roundingPad(maxAbs(c) + r)};
}

Sphere sphereAround(const Obb& b) {
    if (b.empty()) return {};
    const float r = glm::length(b.half);
    return Sphere{b.center, r + roundingPad(maxAbs(b.center) + r)};
}

Aabb aabbAround(const Obb& b) {
    if (b.empty()) return {};
    const glm::vec3 e = glm::abs(b.axes[0]) * b.half.x + glm::abs(b.axes[1]) * b.half.y +
                        glm::abs(b.axes[2]) * b.half.z;
    const glm::vec3 pad{roundingPad(maxAbs(b.center) + maxAbs(e))};
    return Aabb{b.center - e - pad, b.center + e + pad};
}

Aabb aabbAround(const Sphere& s) {
    if (s.empty()) return {};
    const glm::vec3 pad{roundingPad(maxAbs(s.center) + s.radius)};
    return Aabb{s.center - glm::vec3(s.radius) - pad, s.center + glm::vec3(s.radius) + pad};
}

float largestAbsCoordinate(const Aabb& b) {
    if (b.empty() || !isFinite(b)) return 0.0f;
    return std::max({std::fabs(b.min.x), std::fabs(b.min.y), std::fabs(b.min.z), std::fabs(b.max.x),
                     std::fabs(b.max.y), std::fabs(b.max.z)});
}

Aabb transformAabb(const glm::mat4& m, const Aabb& b) {
    // Non-finite first: NaN also reads as empty, and a NaN volume must stay one (never culled).
    if (!isFinite(b)) return Aabb{glm::vec3(NAN), glm::vec3(NAN)};
    if (b.empty()) return {};
    const glm::vec3 c = glm::vec3(m * glm::vec4(b.center(), 1.0f));
    const glm::vec3 e = b.extent();
    const glm::mat3 a{m};
    const glm::vec3 r = glm::abs(a[0]) * e.x + glm::abs(a[1]) * e.y + glm::abs(a[2]) * e.z;
    const glm::vec3 pad{roundingPad(maxAbs(c) + maxAbs(r))};
    return Aabb{c - r - pad, c + r + pad};
}

void ObbInAxes::add(const Obb& b) {
    if (b.empty()) return;
    const glm::dvec3 c = glm::transpose(axes_) * glm::dvec3(b.center);
    const glm::dvec3 half{b.half};
    glm::dvec3 reach{0.0};
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) reach[j] += std::fabs(glm::dot(axes_[j], glm::dvec3(b.axes[i]))) * half[i];
    lo_ = any_ ? glm::min(lo_, c - reach) : c - reach;
    hi_ = any_ ? glm::max(hi_, c + reach) : c + reach;
    any_ = true;
}

Obb ObbInAxes::result() const { return any_ ? boxOverRange(axes_, lo_, hi_) : Obb{}; }

Obb transformObb(const glm::mat4& m, const Obb& b) {
    if (!isFinite(b)) return Obb{glm::vec3(NAN), glm::mat3(1.0f), glm::vec3(NAN)};  // before empty(): NaN reads as empty
    if (b.empty()) return {};
    const glm::dmat3 l{glm::dmat4(m)};
    const glm::dvec3 image[3] = {l * glm::dvec3(b.axes[0]), l * glm::dvec3(b.axes[1]), l * glm::dvec3(b.axes[2])};
    // Gram-Schmidt on the images: for a rigid motion they are already orthonormal, and the box
    // below is the image itself; for a singular matrix the world axes serve.
    glm::dmat3 axes{1.0};
    const double l0 = glm::length(image[0]);
    const glm::dvec3 e1 = image[1] - glm::dot(image[1], image[0]) / (l0 * l0) * image[0];
    if (l0 > 0.0 && glm::length(e1) > 0.0) {
        axes[0] = image[0] / l0;
        axes[1] = glm::normalize(e1);
        axes[2] = glm::cross(axes[0], axes[1]);
    }
    // The transformed box is the parallelepiped centre + sum_i t_i * image_i * half_i, |t_i| <= 1;
    // its reach along a unit axis e is sum_i |image_i . e| * half_i.
    const glm::dvec3 half{b.half};
    glm::dvec3 reach{0.0};
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) reach[j] += std::fabs(glm::dot(image[i], axes[j])) * half[i];
    Obb out;
    out.center = glm::vec3(glm::dvec3(glm::dmat4(m) * glm::dvec4(glm::dvec3(b.center), 1.0)));
    out.axes = glm::mat3(axes);
    const glm::vec3 h = glm::vec3(reach);
    out.half = h + glm::vec3(roundingPad(maxAbs(out.center) + maxAbs(h)));
    return out;
}

Sphere transformSphere(const glm::mat4& m, const Sphere& s) {
    if (!isFinite(s)) return Sphere{glm::vec3(NAN), NAN};  // before empty(): NaN reads as empty
    if (s.empty()) return {};
    // The largest stretch of l is the square root of l^T l's largest eigenvalue, which no row sum
    // of |l^T l| is below (Gershgorin); for a rigid motion l^T l is the identity and the bound 1.
    const glm::dmat3 l{glm::dmat4(m)};
    const glm::dmat3 g = glm::transpose(l) * l;
    double rowSum = 0.0;
    for (int r = 0; r < 3; ++r) rowSum = std::max(rowSum, std::fabs(g[0][r]) + std::fabs(g[1][r]) + std::fabs(g[2][r]));
    const glm::vec3 c = glm::vec3(glm::dvec3(glm::dmat4(m) * glm::dvec4(glm::dvec3(s.center), 1.0)));
    const auto r = static_cast<float>(double(s.radius) * std::sqrt(rowSum));
    return Sphere{c, r + roundingPad(maxAbs(c) + r)};
}

Sphere merge(const Sphere& a, const Sphere& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    const glm::dvec3 ca{a.center}, cb{b.center};
    const double dist = glm::length(cb - ca);
    if (dist + b.radius <= a.radius) return a;
    if (dist + a.radius <= b.radius) return b;
    const double r = (dist + a.radius + b.radius) * 0.5;
    const glm::dvec3 c = ca + (cb - ca) * ((r - a.radius) / dist);
    const float magnitude = maxAbs(glm::vec3(c)) + static_cast<float>(r);
    return Sphere{glm::vec3(c), static_cast<float>(r) + roundingPad(magnitude)};
}

bool contains(const Aabb& outer, const Aabb& inner, float tolerance) {
    if (inner.empty()) return true;
    return glm::all(glm::lessThanEqual(outer.min - glm::vec3(tolerance), inner.min)) &&
           glm::all(glm::greaterThanEqual(outer.max + glm::vec3(tolerance), inner.max));
}

bool contains(const Sphere& outer, const glm::vec3& p, float tolerance) {
    return glm::length(glm::dvec3(p) - glm::dvec3(outer.center)) <= double(outer.radius) + tolerance;
}

bool contains(const Sphere& outer, const Sphere& inner, float tolerance) {
    if (inner.empty()) return true;
    const double d = glm::length(glm::dvec3(inner.center) - glm::dvec3(outer.center));
    return d + inner.radius <= double(outer.radius) + tolerance;
}

bool contains(const Obb& outer, const glm::vec3& p, float tolerance) {
    const glm::dvec3 d = glm::dvec3(p) - glm::dvec3(outer.center);
    for (int k = 0; k < 3; ++k) {
        if (std::fabs(glm::dot(d, glm::dvec3(outer.axes[k]))) > double(outer.half[k]) + tolerance)
            return false;
    }
    return true;
}

bool contains(const Obb& outer, const Obb& inner, float tolerance) {
    if (inner.empty()) return true;
    for (int i = 0; i < 8; ++i)
        if (!contains(outer, inner.corner(i), tolerance)) return false;
    return true;
}

}  // namespace vfc
