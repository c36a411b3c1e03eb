#include "cull/flat_boxes.h"

#include "cull/bv_kinds.h"

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace vfc {

void FlatBoxes::build(const CullHierarchy& h) {
    count = h.leafCount();
    paddedCount = (count + 63) / 64 * 64;
    for (auto& axis : bound) axis.assign(paddedCount, kHotNaN);
    for (uint32_t leaf = 0; leaf < count; ++leaf) {
        const Aabb& b = h.aabb[h.leafNode[leaf]];
        if (b.empty() || !isFinite(b)) continue;  // NaN: never outside
        for (int a = 0; a < 3; ++a) bound[a][leaf] = b.min[a], bound[3 + a][leaf] = b.max[a];
    }
}

void flatCullScalar(const FlatBoxes& boxes, const WidePlanes& pl, uint64_t* visible) {
    const float* src[kPlaneCount][3];
    for (int p = 0; p < kPlaneCount; ++p)
        for (int a = 0; a < 3; ++a) src[p][a] = boxes.bound[pl.nIndex[p][a]].data();
    for (uint32_t base = 0; base < boxes.paddedCount; base += 64) {
        uint64_t outside = 0;
        for (uint32_t b = 0; b < 64; ++b) {
            const uint32_t i = base + b;
            bool out = false;
            for (int p = 0; p < kPlaneCount; ++p) {
                const float lo = (pl.nx[p] * src[p][0][i] + pl.ny[p] * src[p][1][i]) + pl.nz[p] * src[p][2][i];
                out |= lo + pl.dOut[p] > 0.0f;
            }
            outside |= uint64_t(out) << b;
        }
        visible[base / 64] = ~outside;
    }
}

void flatCullSse2(const FlatBoxes& boxes, const WidePlanes& pl, uint64_t* visible) {
#if defined(__SSE2__)
    const __m128 zero = _mm_setzero_ps();
    __m128 nx[kPlaneCount], ny[kPlaneCount], nz[kPlaneCount], dOut[kPlaneCount];
    const float* src[kPlaneCount][3];
    for (int p = 0; p < kPlaneCount; ++p) {
        nx[p] = _mm_set1_ps(pl.nx[p]), ny[p] = _mm_set1_ps(pl.ny[p]), nz[p] = _mm_set1_ps(pl.nz[p]);
        dOut[p] = _mm_set1_ps(pl.dOut[p]);
        for (int a = 0; a < 3; ++a) src[p][a] = boxes.bound[pl.nIndex[p][a]].data();
    }
    for (uint32_t base = 0; base < boxes.paddedCount; base += 64) {
        uint64_t outside = 0;
        for (uint32_t g = 0; g < 64; g += 4) {
            const uint32_t i = base + g;
            __m128 out = _mm_setzero_ps();
            for (int p = 0; p < kPlaneCount; ++p) {
                const __m128 lo = _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx[p], _mm_loadu_ps(src[p][0] + i)),
                                                        _mm_mul_ps(ny[p], _mm_loadu_ps(src[p][1] + i))),
                                             _mm_mul_ps(nz[p], _mm_loadu_ps(src[p][2] + i)));
                out = _mm_or_ps(out, _mm_cmpgt_ps(_mm_add_ps(lo, dOut[p]), zero));
            }
            outside |= static_cast<uint64_t>(static_cast<uint32_t>(_mm_movemask_ps(out))) << g;
        }
        visible[base / 64] = ~outside;
    }
#else
    flatCullScalar(boxes, pl, visible);
#endif
}

}  // namespace vfc
