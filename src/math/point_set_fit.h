#pragma once
// The point fits of bounds.h (aabbFromPoints, obbFromPoints, obbFromPointsWithAxes) over a point
// set given as a visitor instead of an array, for sets too large to hold: the OBB corners of a
// flat file's root node's 2 million children are 16 million points (192 MB). `each(f)` must call
// f(point) for every point, in the same order each time; a fit walks the set up to four times.
// The array versions in bounds.cpp are these templates, so both give the same boxes bit for bit.

#include "math/symmetric_eigen.h"
#include "vfc/math/bounds.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstddef>

namespace vfc::point_fit {

inline bool finite3(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Float rounding in the constructions of bounds.cpp is bounded by a few ulps of the largest
// coordinate involved; growing results by this much keeps every input point inside.
inline float roundingPad(float magnitude) { return 8.0f * FLT_EPSILON * (magnitude + 1e-30f); }

inline float maxAbs(const glm::vec3& v) { return std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)}); }

// The box with orthonormal `axes` over the coordinate range [lo, hi] along them, padded.
inline Obb boxOverRange(const glm::dmat3& axes, const glm::dvec3& lo, const glm::dvec3& hi) {
    Obb b;
    b.axes = glm::mat3(axes);
    b.center = glm::vec3(axes * ((lo + hi) * 0.5));
    const glm::vec3 half = glm::vec3((hi - lo) * 0.5);
    b.half = half + glm::vec3(roundingPad(maxAbs(b.center) + maxAbs(half)));
    return b;
}

struct Census {
    size_t count = 0;
    bool finite = true;  // geometry with a non-finite vertex has no known extent: NaN volumes
};

template <class Each>
Census census(const Each& each) {
    Census c;
    each([&c](const glm::vec3& p) {
        ++c.count;
        c.finite = c.finite && finite3(p);
    });
    return c;
}

template <class Each>
Aabb aabbOf(const Each& each) {
    if (!census(each).finite) return Aabb{glm::vec3(NAN), glm::vec3(NAN)};
    Aabb b;
    each([&b](const glm::vec3& p) { b.expand(p); });
    return b;
}

// The box with orthonormal `axes` around finite, non-empty points.
template <class Each>
Obb boxWithAxes(const Each& each, const glm::dmat3& axes) {
    glm::dvec3 lo{DBL_MAX}, hi{-DBL_MAX};
    const glm::dmat3 toAxes = glm::transpose(axes);
    each([&](const glm::vec3& p) {
        const glm::dvec3 q = toAxes * glm::dvec3(p);
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    });
    return boxOverRange(axes, lo, hi);
}

// Principal axes of the points (PCA), then the box around them along those axes.
template <class Each>
Obb obbOf(const Each& each) {
    const Census c = census(each);
    if (c.count == 0) return {};
    if (!c.finite) return Obb{glm::vec3(NAN), glm::mat3(1.0f), glm::vec3(NAN)};
    glm::dvec3 mean{0.0};
    each([&mean](const glm::vec3& p) { mean += glm::dvec3(p); });
    mean /= static_cast<double>(c.count);
    glm::dmat3 cov{0.0};
    each([&](const glm::vec3& p) {
        const glm::dvec3 d = glm::dvec3(p) - mean;
        cov += glm::outerProduct(d, d);
    });
    return boxWithAxes(each, symmetricEigenvectors(cov));
}

template <class Each>
Obb obbWithAxesOf(const Each& each, const glm::mat3& axes) {
    const Census c = census(each);
    if (c.count == 0) return {};
    if (!c.finite) return Obb{glm::vec3(NAN), glm::mat3(1.0f), glm::vec3(NAN)};
    return boxWithAxes(each, glm::dmat3(axes));
}

// The visitor over an array.
inline auto each(std::span<const glm::vec3> points) {
    return [points](const auto& f) {
        for (const glm::vec3& p : points) f(p);
    };
}

}  // namespace vfc::point_fit
