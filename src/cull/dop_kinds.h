#pragma once
// k-DOPs (discrete oriented polytopes, Klosowski et al.) as bounding-volume kinds of the paper's
// culler: the paper's future work (section 5) asks for them. A k-DOP is k/2 slabs along fixed
// directions: the 14-DOP the three coordinate axes and the four cube diagonals, the 18-DOP the
// coordinate axes and the six face diagonals. docs/culling.md "k-DOPs" derives the test.
//
// The n/p selection of a DOP: a plane normal n is written, once per frame, as a non-negative
// combination of three slab directions (the corner of the DOP's direction set whose cone holds n),
// n = c0 u0 + c1 u1 + c2 u2; then min n.x >= sum c_k min_k(u_k.x) and max n.x <= sum c_k max_k,
// three products each, with the slab ends chosen by the coefficients' signs as the n- and
// p-vertex are chosen for a box. The box part of the DOP (the coordinate slabs) is tested as
// AabbKind tests a box, bit for bit, and the tighter of the two bounds is kept: a DOP is never
// looser than its box.
//
// Volumes: a leaf's DOP encloses its OBB (from the box's corners, rounded outwards); an inner
// node's is the slab-wise union of its children's. Empty or non-finite volumes are NaN, as in
// bv_kinds.h, so that such a leaf is never culled; a non-finite one's NaN reaches every ancestor,
// while an empty leaf (nothing to draw) is left out of its ancestors' unions, as HierarchyBuilder
// leaves it out of their boxes. A node whose union stays empty is NaN too.

#include "cull/bv_kinds.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <vector>

namespace vfc {

// The slab directions (integer, not normalized: u.x is exact for the coordinate ones), the three
// coordinate axes first, and the decomposition of a normal onto three of them.
struct Dop14Axes {
    static constexpr const char* kName = "vfc-dop14";
    static constexpr int kCount = 7;
    static constexpr std::array<std::array<int, 3>, kCount> kAxes = {
        {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {1, 1, -1}, {1, -1, 1}, {1, -1, -1}}};
    // n = sum coef[k] * kAxes[axis[k]] (coefficients signed: a negative one stands for -u).
    static void decompose(const glm::vec3& n, uint8_t axis[3], float coef[3]);
};

struct Dop18Axes {
    static constexpr const char* kName = "vfc-dop18";
    static constexpr int kCount = 9;
    static constexpr std::array<std::array<int, 3>, kCount> kAxes = {
        {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, -1, 0}, {1, 0, 1}, {1, 0, -1}, {0, 1, 1}, {0, 1, -1}}};
    static void decompose(const glm::vec3& n, uint8_t axis[3], float coef[3]);
};

template <class Axes>
struct DopKind {
    using SlabAxes = Axes;
    static constexpr const char* kName = Axes::kName;
    static constexpr bool kOctantNeedsRadiusCheck = true;
    static constexpr int kSlabs = Axes::kCount;
    // One frustum plane's DOP bound: three slab ends for the n side, three for the p side.
    struct Plane {
        float coef[3];
        uint8_t lo[3], hi[3];  // into a node's {min_0 .. min_{k-1}, max_0 .. max_{k-1}}
    };
    struct Data {
        std::vector<std::array<float, 2 * kSlabs>> dop;
        std::vector<glm::vec4> sphere;  // around the coordinate slabs' box, for the octant test
        std::array<Plane, kPlaneCount> planes{};  // this frame's, from prepareFrame()

        void build(const CullHierarchy& h);
        void prepareFrame(const Frustum& f) {
            for (int p = 0; p < kPlaneCount; ++p) {
                uint8_t axis[3];
                float coef[3];
                Axes::decompose(f.planes[p].n, axis, coef);
                Plane& pl = planes[p];
                for (int k = 0; k < 3; ++k) {
                    pl.coef[k] = coef[k];
                    pl.lo[k] = static_cast<uint8_t>(axis[k] + (coef[k] >= 0.0f ? 0 : kSlabs));
                    pl.hi[k] = static_cast<uint8_t>(axis[k] + (coef[k] >= 0.0f ? kSlabs : 0));
                }
            }
        }
    };
    template <bool>
    static inline void extent(const Data& d, uint32_t i, const PlaneRecord& pl, float& lo, float& hi) {
        const float* v = d.dop[i].data();
        const glm::vec3& n = pl.n;
        float boxLo, boxHi;
        basicBoxRange<kSlabs>(v, n, boxLo, boxHi);
        const Plane& p = d.planes[pl.id];
        const float dopLo = p.coef[0] * v[p.lo[0]] + p.coef[1] * v[p.lo[1]] + p.coef[2] * v[p.lo[2]];
        const float dopHi = p.coef[0] * v[p.hi[0]] + p.coef[1] * v[p.hi[1]] + p.coef[2] * v[p.hi[2]];
        // std::max/min return their first argument when a comparison fails: a NaN box stays NaN.
        lo = std::max(boxLo, dopLo);
        hi = std::min(boxHi, dopHi);
    }
    static inline glm::vec4 boundingSphere(const Data& d, uint32_t i) { return d.sphere[i]; }
};

using Dop14Kind = DopKind<Dop14Axes>;
using Dop18Kind = DopKind<Dop18Axes>;

template <class Axes>
void DopKind<Axes>::Data::build(const CullHierarchy& h) {
    const uint32_t count = h.nodeCount();
    std::array<float, 2 * kSlabs> none;
    for (int k = 0; k < kSlabs; ++k) none[k] = INFINITY, none[kSlabs + k] = -INFINITY;
    dop.assign(count, none);
    std::array<float, 2 * kSlabs> nan;
    nan.fill(kHotNaN);
    std::vector<uint8_t> emptyLeaf(count, 0);  // left out of the unions
    for (uint32_t i = 0; i < count; ++i) {
        if (!h.isLeaf(i)) continue;
        const Obb& b = h.obb[i];
        if (b.empty() || !isFinite(b)) {
            dop[i] = nan;
            emptyLeaf[i] = b.empty() && isFinite(b);
            continue;
        }
        // u.x over the box: u.c +- sum |u.(axis_j half_j)|, in double, then rounded outwards.
        const glm::dvec3 c(b.center);
        const glm::dvec3 a[3] = {glm::dvec3(b.axes[0]) * double(b.half.x), glm::dvec3(b.axes[1]) * double(b.half.y),
                                 glm::dvec3(b.axes[2]) * double(b.half.z)};
        for (int k = 0; k < kSlabs; ++k) {
            const glm::dvec3 u(Axes::kAxes[k][0], Axes::kAxes[k][1], Axes::kAxes[k][2]);
            const double mid = glm::dot(u, c);
            const double r = std::fabs(glm::dot(u, a[0])) + std::fabs(glm::dot(u, a[1])) + std::fabs(glm::dot(u, a[2]));
            const double margin = 4.0 * DBL_EPSILON * (std::fabs(mid) + r);
            dop[i][k] = std::nextafter(static_cast<float>(mid - r - margin), -INFINITY);
            dop[i][kSlabs + k] = std::nextafter(static_cast<float>(mid + r + margin), INFINITY);
        }
    }
    // Children follow their parent: walking backwards merges each node before its parent reads it.
    for (uint32_t i = count; i-- > 1;) {
        if (emptyLeaf[i]) continue;
        auto& parent = dop[static_cast<uint32_t>(h.parent[i])];
        const auto& child = dop[i];
        for (int k = 0; k < kSlabs; ++k) {
            // A NaN child makes the parent NaN (the comparisons fail on NaN, the != catches it).
            const float lo = child[k], hi = child[kSlabs + k];
            if (lo < parent[k] || lo != lo) parent[k] = lo;
            if (hi > parent[kSlabs + k] || hi != hi) parent[kSlabs + k] = hi;
        }
    }
    sphere.resize(count);
    for (uint32_t i = 0; i < count; ++i) {
        if (!(dop[i][0] <= dop[i][kSlabs])) dop[i] = nan;  // nothing below it to enclose (or NaN)
        const auto& v = dop[i];
        const Aabb box{glm::vec3(v[0], v[1], v[2]), glm::vec3(v[kSlabs], v[kSlabs + 1], v[kSlabs + 2])};
        sphere[i] = (box.empty() || !isFinite(box)) ? glm::vec4(kHotNaN) : hotSphere(sphereAround(box));
    }
}

}  // namespace vfc
