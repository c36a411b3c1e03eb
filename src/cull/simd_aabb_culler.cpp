// Beyond the paper: the AABB test as centre/extent (s = n.c + d, r = |n|.e) against all six
// planes at once in SIMD lanes, with no per-plane branch. One branch per node remains (OUTSIDE /
// INSIDE / recurse). Masking and plane-coherency have nothing left to save here: every plane costs
// the same lane. Same traversal skeleton and hot box layout as every other culler.
#include "cull/baseline_cullers.h"
#include "cull/center_extent.h"
#include "cull/stateless_culler.h"

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace vfc {
namespace {

class SimdAabbCuller final : public StatelessCuller<CenterExtentData> {
public:
    SimdAabbCuller() : StatelessCuller("simd-aabb") {}

private:
    VFC_STATELESS_DISPATCH

    template <bool kCount>
    void runImpl(const Frustum& f, VisibleSet& out, CullStats* stats) {
        const PlaneLanes l = planeLanes(f);
        const CenterExtent* boxes = data_.box.data();
        uint64_t visited = 0;
#if defined(__SSE2__)
        __m128 nx[2], ny[2], nz[2], ax[2], ay[2], az[2], dOut[2], dIn[2];
        for (int g = 0; g < 2; ++g) {
            nx[g] = _mm_load_ps(l.nx + 4 * g), ny[g] = _mm_load_ps(l.ny + 4 * g), nz[g] = _mm_load_ps(l.nz + 4 * g);
            ax[g] = _mm_load_ps(l.ax + 4 * g), ay[g] = _mm_load_ps(l.ay + 4 * g), az[g] = _mm_load_ps(l.az + 4 * g);
            dOut[g] = _mm_load_ps(l.dOut + 4 * g), dIn[g] = _mm_load_ps(l.dIn + 4 * g);
        }
        auto test = [&](uint32_t i, uint8_t, uint8_t&) -> Classification {
            if constexpr (kCount) ++visited;
            const __m128 c = _mm_load_ps(boxes[i].c), e = _mm_load_ps(boxes[i].e);
            const __m128 cx = _mm_shuffle_ps(c, c, 0x00), cy = _mm_shuffle_ps(c, c, 0x55), cz = _mm_shuffle_ps(c, c, 0xaa);
            const __m128 ex = _mm_shuffle_ps(e, e, 0x00), ey = _mm_shuffle_ps(e, e, 0x55), ez = _mm_shuffle_ps(e, e, 0xaa);
            int outside = 0, inside = 0;
            for (int g = 0; g < 2; ++g) {
                const __m128 s = _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx[g], cx), _mm_mul_ps(ny[g], cy)), _mm_mul_ps(nz[g], cz));
                const __m128 r = _mm_add_ps(_mm_add_ps(_mm_mul_ps(ax[g], ex), _mm_mul_ps(ay[g], ey)), _mm_mul_ps(az[g], ez));
                // OUTSIDE a plane: s + dOut > r. Inside it: s + dIn + r <= 0 (false for NaN).
                outside |= _mm_movemask_ps(_mm_cmpgt_ps(_mm_add_ps(s, dOut[g]), r)) << (4 * g);
                inside |= _mm_movemask_ps(_mm_cmple_ps(_mm_add_ps(_mm_add_ps(s, dIn[g]), r), _mm_setzero_ps())) << (4 * g);
            }
            if (outside) return Classification::Outside;
            return inside == 0xff ? Classification::Inside : Classification::Intersecting;
        };
#else
        auto test = [&](uint32_t i, uint8_t, uint8_t&) -> Classification {
            if constexpr (kCount) ++visited;
            const CenterExtent& b = boxes[i];
            bool straddles = false;
            for (int p = 0; p < kPlaneCount; ++p) {
                const float s = l.nx[p] * b.c[0] + l.ny[p] * b.c[1] + l.nz[p] * b.c[2];
                const float r = l.ax[p] * b.e[0] + l.ay[p] * b.e[1] + l.az[p] * b.e[2];
                if (s + l.dOut[p] > r) return Classification::Outside;
                if (!(s + l.dIn[p] + r <= 0.0f)) straddles = true;
            }
            return straddles ? Classification::Intersecting : Classification::Inside;
        };
#endif
        traverseHierarchy<false, kCount>(topology_, test, out, stats);
        if constexpr (kCount) stats->planeTests += visited * kPlaneCount;
    }
};

}  // namespace

std::unique_ptr<Culler> makeSimdAabbCuller() { return std::make_unique<SimdAabbCuller>(); }

}  // namespace vfc
