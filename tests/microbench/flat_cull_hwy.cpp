// flat_cull_hwy.h with Highway 1.0 (Debian's libhwy-dev): foreach_target.h compiles this file once
// per target it supports; HWY_DYNAMIC_DISPATCH picks the best the CPU has on the first call. The
// arithmetic is flatCullScalar's, in its order; the file builds with -ffp-contract=off like
// vfc_cull, so no target fuses a multiply and an add and every one gives the scalar's bits.
#include "flat_cull_hwy.h"

#include <cstring>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "flat_cull_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace vfc::bench {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void FlatCull(const FlatBoxes& boxes, const WidePlanes& pl, uint64_t* visible) {
    const hn::ScalableTag<float> d;
    const size_t lanes = hn::Lanes(d);  // 1 to 16 on x86: a 64-box word takes whole vectors
    const auto zero = hn::Zero(d);
    const float* src[kPlaneCount][3];
    for (int p = 0; p < kPlaneCount; ++p)
        for (int a = 0; a < 3; ++a) src[p][a] = boxes.bound[pl.nIndex[p][a]].data();
    const uint64_t laneBits = lanes >= 64 ? ~uint64_t{0} : (uint64_t{1} << lanes) - 1;
    for (uint32_t base = 0; base < boxes.paddedCount; base += 64) {
        uint64_t outside = 0;
        for (size_t g = 0; g < 64; g += lanes) {
            const size_t i = base + g;
            auto out = zero;
            for (int p = 0; p < kPlaneCount; ++p) {
                const auto lo = hn::Add(hn::Add(hn::Mul(hn::Set(d, pl.nx[p]), hn::LoadU(d, src[p][0] + i)),
                                                hn::Mul(hn::Set(d, pl.ny[p]), hn::LoadU(d, src[p][1] + i))),
                                        hn::Mul(hn::Set(d, pl.nz[p]), hn::LoadU(d, src[p][2] + i)));
                out = hn::Or(out, hn::VecFromMask(d, hn::Gt(hn::Add(lo, hn::Set(d, pl.dOut[p])), zero)));
            }
            uint8_t bytes[8] = {};
            hn::StoreMaskBits(d, hn::MaskFromVec(out), bytes);
            uint64_t bits = 0;
            std::memcpy(&bits, bytes, sizeof bits);
            outside |= (bits & laneBits) << g;
        }
        visible[base / 64] = ~outside;
    }
}

int64_t Target() { return HWY_TARGET; }

}  // namespace HWY_NAMESPACE
}  // namespace vfc::bench
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vfc::bench {

HWY_EXPORT(FlatCull);
HWY_EXPORT(Target);

void flatCullHighway(const FlatBoxes& boxes, const WidePlanes& planes, uint64_t* visible) {
    HWY_DYNAMIC_DISPATCH(FlatCull)(boxes, planes, visible);
}

std::string highwayTargetName() { return hwy::TargetName(HWY_DYNAMIC_DISPATCH(Target)()); }

bool flatCullHighwayAvx2(const FlatBoxes& boxes, const WidePlanes& planes, uint64_t* visible) {
#if HWY_TARGETS & HWY_AVX2
    static const bool supported = hwy::SupportedTargets() & HWY_AVX2;  // CPUID: microseconds a call
    if (!supported) return false;
    N_AVX2::FlatCull(boxes, planes, visible);
    return true;
#else
    (void)boxes, (void)planes, (void)visible;
    return false;
#endif
}

}  // namespace vfc::bench
#endif
