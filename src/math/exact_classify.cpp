#include "vfc/math/exact_classify.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace vfc {
namespace {

using Corners = std::array<glm::dvec3, 8>;

Corners cornersOf(const Obb& b) {
    Corners out;
    const glm::dvec3 c{b.center};
    const glm::dvec3 ax[3] = {glm::dvec3(b.axes[0]) * double(b.half.x), glm::dvec3(b.axes[1]) * double(b.half.y),
                              glm::dvec3(b.axes[2]) * double(b.half.z)};
    for (int i = 0; i < 8; ++i)
        out[i] = c + ((i & 1) ? ax[0] : -ax[0]) + ((i & 2) ? ax[1] : -ax[1]) + ((i & 4) ? ax[2] : -ax[2]);
    return out;
}

Corners cornersOf(const Aabb& b) {
    Corners out;
    for (int i = 0; i < 8; ++i)
        out[i] = glm::dvec3((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z);
    return out;
}

double planeDistance(const glm::dvec4& p, const glm::dvec3& x) { return glm::dot(glm::dvec3(p), x) + p.w; }

// Polyhedron vs polyhedron by separating axes; both given by corners, the box by its edge axes.
Classification classifyCorners(const Frustum& f, const Corners& box, const glm::dvec3 (&boxAxes)[3]) {
    bool allInside = true;
    for (const auto& p : f.exactPlanes) {
        double lo = DBL_MAX, hi = -DBL_MAX;
        for (const auto& c : box) {
            const double d = planeDistance(p, c);
            lo = std::min(lo, d);
            hi = std::max(hi, d);
        }
        if (lo > 0) return Classification::Outside;
        if (hi > 0) allInside = false;
    }
    if (allInside) return Classification::Inside;

    auto separated = [&](const glm::dvec3& axis) {
        const double len = glm::length(axis);
        if (!(len > 1e-12)) return false;
        double bl = DBL_MAX, bh = -DBL_MAX, fl = DBL_MAX, fh = -DBL_MAX;
        for (const auto& c : box) {
            const double d = glm::dot(axis, c);
            bl = std::min(bl, d), bh = std::max(bh, d);
        }
        for (const auto& c : f.exactCorners) {
            const double d = glm::dot(axis, c);
            fl = std::min(fl, d), fh = std::max(fh, d);
        }
        return bl > fh || fl > bh;
    };
    for (const auto& a : boxAxes)
        if (separated(a)) return Classification::Outside;
    const auto& c = f.exactCorners;
    const glm::dvec3 frustumEdges[6] = {c[1] - c[0], c[2] - c[0], c[4] - c[0], c[5] - c[1], c[6] - c[2], c[7] - c[3]};
    for (const auto& a : boxAxes)
        for (const auto& e : frustumEdges)
            if (separated(glm::cross(a, e))) return Classification::Outside;
    return Classification::Intersecting;
}

double distanceToSegment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
    const glm::dvec3 ab = b - a;
    const double t = std::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), 1e-300), 0.0, 1.0);
    return glm::length(p - (a + ab * t));
}

}  // namespace

const char* toString(Classification c) {
    switch (c) {
        case Classification::Outside: return "outside";
        case Classification::Inside: return "inside";
        case Classification::Intersecting: return "intersecting";
    }
    return "?";
}

Classification classifyExact(const Frustum& f, const Aabb& box) {
    if (box.empty() || !isFinite(box)) return Classification::Intersecting;
    const glm::dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    return classifyCorners(f, cornersOf(box), axes);
}

Classification classifyExact(const Frustum& f, const Obb& box) {
    if (box.empty() || !isFinite(box)) return Classification::Intersecting;
    const glm::dvec3 axes[3] = {glm::dvec3(box.axes[0]), glm::dvec3(box.axes[1]), glm::dvec3(box.axes[2])};
    return classifyCorners(f, cornersOf(box), axes);
}

double distanceToFrustum(const Frustum& f, const glm::dvec3& p) {
    bool inside = true;
    for (const auto& pl : f.exactPlanes)
        if (planeDistance(pl, p) > 0) inside = false;
    if (inside) return 0.0;
    // Outside a convex polyhedron the nearest point lies on its boundary: the minimum over the
    // faces of the distance to each face polygon.
    static constexpr int kFaces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
    const auto& c = f.exactCorners;
    double best = DBL_MAX;
    for (int face = 0; face < 6; ++face) {
        const glm::dvec4& pl = f.exactPlanes[face];
        const glm::dvec3 n{pl};
        const double dist = planeDistance(pl, p);
        const glm::dvec3 q = p - n * dist;  // projection onto the face plane
        // Inside the polygon means on the same side of every edge as the polygon's centroid.
        const glm::dvec3 mid = (c[kFaces[face][0]] + c[kFaces[face][1]] + c[kFaces[face][2]] + c[kFaces[face][3]]) * 0.25;
        bool within = true;
        int sides = 0;
        for (int e = 0; e < 4; ++e) {
            const glm::dvec3& a = c[kFaces[face][e]];
            const glm::dvec3& b = c[kFaces[face][(e + 1) % 4]];
            // An edge within rounding of its corners' coordinates (a needle frustum's near edges far
            // from the origin, 10^-10 m long at 10^6 m) has no direction to judge a side by: it is
            // left out, and a side face of the needle is the triangle of its other three edges. A
            // face with fewer than three such edges (the needle's near face) has no inside: its
            // edges, below, are all of it.
            const double scale = std::max(glm::length(a), glm::length(b));
            if (!(glm::length(b - a) > 64.0 * DBL_EPSILON * scale)) continue;
            ++sides;
            const glm::dvec3 edgeNormal = glm::cross(b - a, n);
            if (glm::dot(edgeNormal, q - a) * glm::dot(edgeNormal, mid - a) < 0) within = false;
        }
        if (sides < 3) within = false;
        if (within) {
            best = std::min(best, std::fabs(dist));
        } else {
            for (int e = 0; e < 4; ++e)
                best = std::min(best, distanceToSegment(p, c[kFaces[face][e]], c[kFaces[face][(e + 1) % 4]]));
        }
    }
    return best;
}

Classification classifyExact(const Frustum& f, const Sphere& s) {
    if (s.empty() || !isFinite(s)) return Classification::Intersecting;
    const glm::dvec3 c{s.center};
    const double r = s.radius;
    bool allInside = true;
    for (const auto& pl : f.exactPlanes) {
        const double d = planeDistance(pl, c);
        if (d > r) return Classification::Outside;
        if (d > -r) allInside = false;
    }
    if (allInside) return Classification::Inside;
    return distanceToFrustum(f, c) > r ? Classification::Outside : Classification::Intersecting;
}

}  // namespace vfc
