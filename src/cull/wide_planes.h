#pragma once
// The six planes as the wide and flat kernels read them: one entry per plane, broadcast across
// the lanes of a node's (or a batch's) boxes. The n- and p-vertex indices pick, per plane, which
// of a box's min/max arrays each coordinate comes from: the choice depends on the normal only, so
// it is the same for every lane.
//
// The arithmetic is the paper's with precomputed n/p indices (vfc-aabb:np), in this order:
//   lo = (nx * b[n0] + ny * b[n1]) + nz * b[n2]   OUTSIDE the plane when lo + dOut > 0
//   hi = (nx * b[p0] + ny * b[p1]) + nz * b[p2]   inside it when hi + dIn <= 0
// Scalar and SIMD kernels evaluate exactly this (no fused multiply-add), so every level returns
// the same verdicts bit for bit; dOut and dIn carry the frustum's rounding slack.

#include "vfc/math/frustum.h"

#include <cstdint>

namespace vfc {

struct WidePlanes {
    float nx[kPlaneCount], ny[kPlaneCount], nz[kPlaneCount];
    float dOut[kPlaneCount], dIn[kPlaneCount];
    uint8_t nIndex[kPlaneCount][3], pIndex[kPlaneCount][3];  // 0..2 min x,y,z; 3..5 max x,y,z
};

inline WidePlanes makeWidePlanes(const Frustum& f) {
    WidePlanes w{};
    for (int p = 0; p < kPlaneCount; ++p) {
        const Plane& pl = f.planes[p];
        w.nx[p] = pl.n.x, w.ny[p] = pl.n.y, w.nz[p] = pl.n.z;
        w.dOut[p] = pl.d - f.slack;
        w.dIn[p] = pl.d + f.slack;
        for (int a = 0; a < 3; ++a) {
            const bool positive = pl.n[a] >= 0.0f;
            w.nIndex[p][a] = static_cast<uint8_t>(positive ? a : 3 + a);  // the minimum of n.x
            w.pIndex[p][a] = static_cast<uint8_t>(positive ? 3 + a : a);
        }
    }
    return w;
}

}  // namespace vfc
