#pragma once
// What the wide traversal and its kernels exchange (a node's lane verdicts, the traversal's stack
// entries), and the scalar kernel every SIMD kernel must agree with. Kept apart from
// wide_traversal.h so that the AVX2 file includes these before its target pragmas: their inline
// functions (a default member initializer makes a constructor) must never be emitted there in an
// AVX2 version the linker could pick for the whole program.

#include "cull/wide_planes.h"
#include "cull/wide_tree.h"

#include <cstdint>

namespace vfc {

// What a kernel answers for one node: per lane, OUTSIDE any plane; per plane, the lanes inside
// it (a masked plane counts as inside for every lane).
struct LaneVerdicts {
    uint32_t outside = 0;
    uint32_t insidePlane[kPlaneCount] = {};
};

// Pending work of the traversal: visit a wide node (with the planes its slots are all inside of),
// or append a leaf range that must come after the subtrees pushed before it.
struct WideStackEntry {
    uint32_t a;     // visit: the wide node; emit: the first leaf
    uint32_t b;     // emit: the end of the range; visit: kVisit
    uint32_t mask;  // visit: planes every slot of the node is inside of
};
inline constexpr uint32_t kVisitEntry = 0xffffffffu;

struct ScalarWideKernel {
    template <int W>
    static void test(const WideNode<W>& n, const WidePlanes& pl, uint32_t mask, LaneVerdicts& v) {
        for (int p = 0; p < kPlaneCount; ++p) {
            if (mask & (1u << p)) {
                v.insidePlane[p] = (1u << W) - 1;
                continue;
            }
            const float *n0 = n.bound[pl.nIndex[p][0]], *n1 = n.bound[pl.nIndex[p][1]], *n2 = n.bound[pl.nIndex[p][2]];
            const float *p0 = n.bound[pl.pIndex[p][0]], *p1 = n.bound[pl.pIndex[p][1]], *p2 = n.bound[pl.pIndex[p][2]];
            uint32_t inside = 0;
            for (int j = 0; j < W; ++j) {
                const float lo = (pl.nx[p] * n0[j] + pl.ny[p] * n1[j]) + pl.nz[p] * n2[j];
                const float hi = (pl.nx[p] * p0[j] + pl.ny[p] * p1[j]) + pl.nz[p] * p2[j];
                if (lo + pl.dOut[p] > 0.0f) v.outside |= 1u << j;
                if (hi + pl.dIn[p] <= 0.0f) inside |= 1u << j;
            }
            v.insidePlane[p] = inside;
        }
    }
};

}  // namespace vfc
