#pragma once
// The AABB as centre and extent, and the six planes in structure-of-arrays lanes, as the SSE
// centre/extent test reads them (simd-aabb, frontier-aabb): s = n.c + d, r = |n|.e, OUTSIDE a
// plane when s + dOut > r, inside it when s + dIn + r <= 0.

#include "cull/bv_kinds.h"

#include <cmath>
#include <vector>

namespace vfc {

// Per node: centre and extent, padded to 8 floats (32 bytes) for aligned loads; NaN when the
// box is empty or non-finite (never culled: NaN compares false both ways).
struct alignas(32) CenterExtent {
    float c[4];  // x, y, z, pad
    float e[4];
};

struct CenterExtentData {
    std::vector<CenterExtent> box;
    void build(const CullHierarchy& h) {
        box.resize(h.nodeCount());
        for (uint32_t i = 0; i < h.nodeCount(); ++i) {
            const Aabb& b = h.aabb[i];
            const bool bad = b.empty() || !isFinite(b);
            const glm::vec3 c = bad ? glm::vec3(kHotNaN) : b.center(), e = bad ? glm::vec3(kHotNaN) : b.extent();
            box[i] = CenterExtent{{c.x, c.y, c.z, 0}, {e.x, e.y, e.z, 0}};
        }
    }
};

// Planes in structure-of-arrays form, 8 lanes: lanes 6 and 7 are padding planes that every box
// is inside of.
struct alignas(32) PlaneLanes {
    float nx[8], ny[8], nz[8], ax[8], ay[8], az[8], dOut[8], dIn[8], d[8];
};

inline PlaneLanes planeLanes(const Frustum& f) {
    PlaneLanes l{};
    for (int p = 0; p < 8; ++p) {
        if (p < kPlaneCount) {
            const Plane& pl = f.planes[p];
            l.nx[p] = pl.n.x, l.ny[p] = pl.n.y, l.nz[p] = pl.n.z;
            l.ax[p] = std::fabs(pl.n.x), l.ay[p] = std::fabs(pl.n.y), l.az[p] = std::fabs(pl.n.z);
            l.dOut[p] = pl.d - f.slack;
            l.dIn[p] = pl.d + f.slack;
            l.d[p] = pl.d;
        } else {
            l.dOut[p] = l.dIn[p] = l.d[p] = -1.0f;  // n = 0: never outside, always inside
        }
    }
    return l;
}

}  // namespace vfc
