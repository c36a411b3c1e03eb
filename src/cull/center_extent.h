#pragma once
// The AABB as centre and extent, and the six planes in structure-of-arrays lanes, as the SSE
// centre/extent test reads them (simd-aabb, frontier-aabb): s = n.c + d, r = |n|.e, OUTSIDE a
// plane when s + dOut > r, inside it when s + dIn + r <= 0.

#include "cull/bv_kinds.h"
#include "vfc/math/exact_classify.h"

#include <cmath>
#include <vector>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace vfc {

// Per node: centre and extent, padded to 8 floats (32 bytes) for aligned loads; NaN when the
// box is empty or non-finite (never culled: NaN compares false both ways).
struct alignas(32) CenterExtent {
    float c[4];  // x, y, z, pad
    float e[4];
};

struct CenterExtentData : PerNodeRecords<CenterExtentData> {
    std::vector<CenterExtent> box;
    void resize(size_t n) { box.resize(n); }
    void set(const CullHierarchy& h, uint32_t i) {
        const Aabb& b = h.aabb[i];
        const bool bad = b.empty() || !isFinite(b);
        const glm::vec3 c = bad ? glm::vec3(kHotNaN) : b.center(), e = bad ? glm::vec3(kHotNaN) : b.extent();
        box[i] = CenterExtent{{c.x, c.y, c.z, 0}, {e.x, e.y, e.z, 0}};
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

// simd-aabb's node test: the planes loaded into registers once per view, then per box all six
// planes in two SSE lanes of four, no branch per plane (scalar where SSE2 is missing).
class CenterExtentTest {
public:
    explicit CenterExtentTest(const PlaneLanes& l) : l_(l) {
#if defined(__SSE2__)
        for (int g = 0; g < 2; ++g) {
            nx_[g] = _mm_load_ps(l.nx + 4 * g), ny_[g] = _mm_load_ps(l.ny + 4 * g), nz_[g] = _mm_load_ps(l.nz + 4 * g);
            ax_[g] = _mm_load_ps(l.ax + 4 * g), ay_[g] = _mm_load_ps(l.ay + 4 * g), az_[g] = _mm_load_ps(l.az + 4 * g);
            dOut_[g] = _mm_load_ps(l.dOut + 4 * g), dIn_[g] = _mm_load_ps(l.dIn + 4 * g), d_[g] = _mm_load_ps(l.d + 4 * g);
        }
#endif
    }

    [[nodiscard]] Classification classify(const CenterExtent& b) const {
        int outsideMask;
        return run<false>(b, outsideMask, nullptr, nullptr);
    }
    // The same verdict, with the planes the box is OUTSIDE of (bit p) and, per plane (8 lanes,
    // 6 and 7 padding), lo = s + d - r and hi = s + d + r: the box's least and greatest distance.
    Classification classify(const CenterExtent& b, int& outsideMask, float* lo, float* hi) const {
        return run<true>(b, outsideMask, lo, hi);
    }

private:
    template <bool kDistances>
    Classification run(const CenterExtent& b, int& outsideMask, float* lo, float* hi) const {
#if defined(__SSE2__)
        const __m128 c = _mm_load_ps(b.c), e = _mm_load_ps(b.e);
        const __m128 cx = _mm_shuffle_ps(c, c, 0x00), cy = _mm_shuffle_ps(c, c, 0x55), cz = _mm_shuffle_ps(c, c, 0xaa);
        const __m128 ex = _mm_shuffle_ps(e, e, 0x00), ey = _mm_shuffle_ps(e, e, 0x55), ez = _mm_shuffle_ps(e, e, 0xaa);
        int outside = 0, inside = 0;
        for (int g = 0; g < 2; ++g) {
            const __m128 s = _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx_[g], cx), _mm_mul_ps(ny_[g], cy)), _mm_mul_ps(nz_[g], cz));
            const __m128 r = _mm_add_ps(_mm_add_ps(_mm_mul_ps(ax_[g], ex), _mm_mul_ps(ay_[g], ey)), _mm_mul_ps(az_[g], ez));
            // OUTSIDE a plane: s + dOut > r. Inside it: s + dIn + r <= 0 (false for NaN).
            outside |= _mm_movemask_ps(_mm_cmpgt_ps(_mm_add_ps(s, dOut_[g]), r)) << (4 * g);
            inside |= _mm_movemask_ps(_mm_cmple_ps(_mm_add_ps(_mm_add_ps(s, dIn_[g]), r), _mm_setzero_ps())) << (4 * g);
            if constexpr (kDistances) {
                const __m128 sd = _mm_add_ps(s, d_[g]);
                _mm_storeu_ps(lo + 4 * g, _mm_sub_ps(sd, r));
                _mm_storeu_ps(hi + 4 * g, _mm_add_ps(sd, r));
            }
        }
        outsideMask = outside;
        if (outside) return Classification::Outside;
        return inside == 0xff ? Classification::Inside : Classification::Intersecting;
#else
        bool straddles = false;
        int outside = 0;
        for (int p = 0; p < kPlaneCount; ++p) {
            const float s = l_.nx[p] * b.c[0] + l_.ny[p] * b.c[1] + l_.nz[p] * b.c[2];
            const float r = l_.ax[p] * b.e[0] + l_.ay[p] * b.e[1] + l_.az[p] * b.e[2];
            if constexpr (kDistances) lo[p] = s + l_.d[p] - r, hi[p] = s + l_.d[p] + r;
            if (s + l_.dOut[p] > r) {
                outside |= 1 << p;
                if constexpr (!kDistances) break;
            }
            if (!(s + l_.dIn[p] + r <= 0.0f)) straddles = true;
        }
        outsideMask = outside;
        if (outside) return Classification::Outside;
        return straddles ? Classification::Intersecting : Classification::Inside;
#endif
    }

    const PlaneLanes& l_;
#if defined(__SSE2__)
    __m128 nx_[2], ny_[2], nz_[2], ax_[2], ay_[2], az_[2], dOut_[2], dIn_[2], d_[2];
#endif
};

}  // namespace vfc
