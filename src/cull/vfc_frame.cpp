#include "cull/vfc_frame.h"

namespace vfc {

void prepareVfcFrame(const Frustum& f, const std::array<uint8_t, kPlaneCount>& baseOrder, bool withOctant,
                     VfcFrame& fr) {
    std::array<PlaneRecord, kPlaneCount> rec;
    for (int p = 0; p < kPlaneCount; ++p) {
        PlaneRecord& r = rec[p];
        r.n = f.planes[p].n;
        r.d = f.planes[p].d;
        r.dOut = f.planes[p].d - f.slack;
        r.dIn = f.planes[p].d + f.slack;
        for (int a = 0; a < 3; ++a) {
            const bool pMax = f.pVertexMax[p][a] != 0;
            r.pIndex[a] = static_cast<uint8_t>(a + (pMax ? 3 : 0));
            r.nIndex[a] = static_cast<uint8_t>(a + (pMax ? 0 : 3));
        }
        r.id = static_cast<uint8_t>(p);
        r.bit = static_cast<uint8_t>(1u << p);
        fr.d[p] = r.d;
    }
    for (int cached = 0; cached <= kPlaneCount; ++cached) {
        int k = 0;
        if (cached < kPlaneCount) fr.ordered[cached][k++] = rec[cached];
        for (uint8_t p : baseOrder)
            if (p != cached) fr.ordered[cached][k++] = rec[p];
    }
    fr.octantUsable = withOctant && f.symmetric;
    for (int o = 0; o < 8 && fr.octantUsable; ++o) {
        // Outer planes of octant o: bit 0 = right half, bit 1 = top half, bit 2 = far half.
        const uint8_t outer[3] = {uint8_t((o & 1) ? kRight : kLeft), uint8_t((o & 2) ? kTop : kBottom),
                                  uint8_t((o & 4) ? kFar : kNear)};
        for (int cached = 0; cached <= kPlaneCount; ++cached) {
            int k = 0;
            if (cached < kPlaneCount) fr.octantOrdered[o][cached][k++] = rec[cached];
            for (uint8_t p : baseOrder)  // keep the base order among the outer planes
                if (p != cached && (p == outer[0] || p == outer[1] || p == outer[2]))
                    fr.octantOrdered[o][cached][k++] = rec[p];
            fr.octantCount[o][cached] = static_cast<uint8_t>(k);
        }
    }
    fr.center = f.center;
    fr.rightAxis = f.rightAxis;
    fr.upAxis = f.upAxis;
    fr.forwardAxis = f.forwardAxis;
    fr.midDepth = f.midDepth;
    fr.halfDepth = f.halfDepth;
    fr.octantRadiusSlope = f.octantRadiusSlope;
}

}  // namespace vfc
