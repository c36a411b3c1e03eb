// The AVX2 kernels: the 8-wide node test and the flat batch test, eight boxes per instruction.
//
// Only the code between the target pragmas is compiled for AVX2. Every header but the
// traversal's (which holds only its template) is included before them, so that no inline function shared with other files
// (std::vector's, VisibleSet's) is emitted here in an AVX2 version the linker could pick for the
// whole program. The traversal template is included inside, so that its instantiation with the
// AVX2 kernel is compiled for AVX2 and inlines the kernel; the kernel type lives in an unnamed
// namespace, which keeps that instantiation local to this file. Callers reach this file only
// when detectedSimdLevel() is Avx2.
#include "cull/flat_boxes.h"
#include "cull/traversal.h"
#include "cull/wide_lanes.h"
#include "cull/wide_planes.h"
#include "cull/wide_tree.h"

#include <bit>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>

#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2")
#endif

#include "cull/wide_kernels.h"

namespace vfc {
namespace {

struct Avx2WideKernel {
    static void test(const WideNode<8>& n, const WidePlanes& pl, uint32_t mask, LaneVerdicts& v) {
        const __m256 zero = _mm256_setzero_ps();
        for (int p = 0; p < kPlaneCount; ++p) {
            if (mask & (1u << p)) {
                v.insidePlane[p] = 0xffu;
                continue;
            }
            const __m256 nx = _mm256_set1_ps(pl.nx[p]), ny = _mm256_set1_ps(pl.ny[p]), nz = _mm256_set1_ps(pl.nz[p]);
            const __m256 lo = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(nx, _mm256_load_ps(n.bound[pl.nIndex[p][0]])),
                                                          _mm256_mul_ps(ny, _mm256_load_ps(n.bound[pl.nIndex[p][1]]))),
                                            _mm256_mul_ps(nz, _mm256_load_ps(n.bound[pl.nIndex[p][2]])));
            const __m256 hi = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(nx, _mm256_load_ps(n.bound[pl.pIndex[p][0]])),
                                                          _mm256_mul_ps(ny, _mm256_load_ps(n.bound[pl.pIndex[p][1]]))),
                                            _mm256_mul_ps(nz, _mm256_load_ps(n.bound[pl.pIndex[p][2]])));
            // Ordered, quiet comparisons: false for a NaN lane, which is then never culled.
            v.outside |= static_cast<uint32_t>(
                _mm256_movemask_ps(_mm256_cmp_ps(_mm256_add_ps(lo, _mm256_set1_ps(pl.dOut[p])), zero, _CMP_GT_OQ)));
            v.insidePlane[p] = static_cast<uint32_t>(
                _mm256_movemask_ps(_mm256_cmp_ps(_mm256_add_ps(hi, _mm256_set1_ps(pl.dIn[p])), zero, _CMP_LE_OQ)));
        }
    }
    template <int W>
    static void test(const WideNode<W>& n, const WidePlanes& pl, uint32_t mask, LaneVerdicts& v) {
        static_assert(W == 8);
        test(static_cast<const WideNode<8>&>(n), pl, mask, v);
    }
};

}  // namespace

WideCullFns<8> wideCullAvx2() {
    return {&traverseWide<8, Avx2WideKernel, false>, &traverseWide<8, Avx2WideKernel, true>};
}

void flatCullAvx2(const FlatBoxes& boxes, const WidePlanes& pl, uint64_t* visible) {
    const __m256 zero = _mm256_setzero_ps();
    __m256 nx[kPlaneCount], ny[kPlaneCount], nz[kPlaneCount], dOut[kPlaneCount];
    const float* src[kPlaneCount][3];
    for (int p = 0; p < kPlaneCount; ++p) {
        nx[p] = _mm256_set1_ps(pl.nx[p]), ny[p] = _mm256_set1_ps(pl.ny[p]), nz[p] = _mm256_set1_ps(pl.nz[p]);
        dOut[p] = _mm256_set1_ps(pl.dOut[p]);
        for (int a = 0; a < 3; ++a) src[p][a] = boxes.bound[pl.nIndex[p][a]].data();
    }
    for (uint32_t base = 0; base < boxes.paddedCount; base += 64) {
        uint64_t outside = 0;
        for (uint32_t g = 0; g < 64; g += 8) {
            const uint32_t i = base + g;
            __m256 out = _mm256_setzero_ps();
            for (int p = 0; p < kPlaneCount; ++p) {
                const __m256 lo = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(nx[p], _mm256_loadu_ps(src[p][0] + i)),
                                                              _mm256_mul_ps(ny[p], _mm256_loadu_ps(src[p][1] + i))),
                                                _mm256_mul_ps(nz[p], _mm256_loadu_ps(src[p][2] + i)));
                out = _mm256_or_ps(out, _mm256_cmp_ps(_mm256_add_ps(lo, dOut[p]), zero, _CMP_GT_OQ));
            }
            outside |= static_cast<uint64_t>(static_cast<uint32_t>(_mm256_movemask_ps(out))) << g;
        }
        visible[base / 64] = ~outside;
    }
}

}  // namespace vfc

#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif

#else  // not x86: detectedSimdLevel() never says Avx2; these only keep the program linking.
#include "cull/wide_kernels.h"

namespace vfc {

WideCullFns<8> wideCullAvx2() { return wideCullScalar<8>(); }
void flatCullAvx2(const FlatBoxes& boxes, const WidePlanes& pl, uint64_t* visible) { flatCullScalar(boxes, pl, visible); }

}  // namespace vfc
#endif
