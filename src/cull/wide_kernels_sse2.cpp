// The scalar and SSE2 (baseline x86-64) instantiations of the wide traversal. SSE2 tests four
// lanes per instruction; an 8-wide node takes two.
#include "cull/wide_kernels.h"

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace vfc {
namespace {

#if defined(__SSE2__)
struct Sse2WideKernel {
    template <int W>
    static void test(const WideNode<W>& n, const WidePlanes& pl, uint32_t mask, LaneVerdicts& v) {
        static_assert(W % 4 == 0);
        const __m128 zero = _mm_setzero_ps();
        for (int p = 0; p < kPlaneCount; ++p) {
            if (mask & (1u << p)) {
                v.insidePlane[p] = (1u << W) - 1;
                continue;
            }
            const __m128 nx = _mm_set1_ps(pl.nx[p]), ny = _mm_set1_ps(pl.ny[p]), nz = _mm_set1_ps(pl.nz[p]);
            const __m128 dOut = _mm_set1_ps(pl.dOut[p]), dIn = _mm_set1_ps(pl.dIn[p]);
            const float *n0 = n.bound[pl.nIndex[p][0]], *n1 = n.bound[pl.nIndex[p][1]], *n2 = n.bound[pl.nIndex[p][2]];
            const float *p0 = n.bound[pl.pIndex[p][0]], *p1 = n.bound[pl.pIndex[p][1]], *p2 = n.bound[pl.pIndex[p][2]];
            uint32_t inside = 0;
            for (int g = 0; g < W; g += 4) {
                const __m128 lo = _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx, _mm_load_ps(n0 + g)), _mm_mul_ps(ny, _mm_load_ps(n1 + g))),
                                             _mm_mul_ps(nz, _mm_load_ps(n2 + g)));
                const __m128 hi = _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx, _mm_load_ps(p0 + g)), _mm_mul_ps(ny, _mm_load_ps(p1 + g))),
                                             _mm_mul_ps(nz, _mm_load_ps(p2 + g)));
                v.outside |= static_cast<uint32_t>(_mm_movemask_ps(_mm_cmpgt_ps(_mm_add_ps(lo, dOut), zero))) << g;
                inside |= static_cast<uint32_t>(_mm_movemask_ps(_mm_cmple_ps(_mm_add_ps(hi, dIn), zero))) << g;
            }
            v.insidePlane[p] = inside;
        }
    }
};
#endif

}  // namespace

template <int W>
WideCullFns<W> wideCullScalar() {
    return {&traverseWide<W, ScalarWideKernel, false>, &traverseWide<W, ScalarWideKernel, true>};
}

template <int W>
WideCullFns<W> wideCullSse2() {
#if defined(__SSE2__)
    return {&traverseWide<W, Sse2WideKernel, false>, &traverseWide<W, Sse2WideKernel, true>};
#else
    return wideCullScalar<W>();
#endif
}

template WideCullFns<4> wideCullScalar<4>();
template WideCullFns<8> wideCullScalar<8>();
template WideCullFns<4> wideCullSse2<4>();
template WideCullFns<8> wideCullSse2<8>();

}  // namespace vfc
