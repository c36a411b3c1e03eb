#include "cull/vfc_frame.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace vfc {
namespace {

double midDepthOf(const Projection& p) { return (p.nearDist + p.farDist) * 0.5; }

}  // namespace

OctantFrame prepareOctantFrame(const Frustum& f) {
    const Projection& proj = f.projection;
    const double mid = midDepthOf(proj);
    OctantFrame o;
    o.center = glm::vec3(f.pose.position + f.pose.forward() * mid);
    o.rightAxis = glm::vec3(f.pose.right());
    o.upAxis = glm::vec3(f.pose.up());
    o.forwardAxis = glm::vec3(f.pose.forward());
    o.midDepth = static_cast<float>(mid);
    o.halfDepth = static_cast<float>((proj.farDist - proj.nearDist) * 0.5);
    // tan of the half angles of a symmetric frustum; slope t / (1 + t) per axis, the smaller wins.
    const double th = proj.right / proj.nearDist, tv = proj.top / proj.nearDist;
    const double slope = std::min(th / (1 + th), tv / (1 + tv));
    o.radiusSlope = static_cast<float>(slope * (1.0 - 1e-5));  // shaved for rounding
    return o;
}

ConeFrame prepareConeFrame(const Frustum& f) {
    const glm::dvec3 eye = f.pose.position;
    glm::dvec3 dirs[4], axis(0.0);
    for (int k = 0; k < 4; ++k) axis += dirs[k] = glm::normalize(f.exactCorners[4 + k] - eye);
    axis = glm::normalize(axis);
    double cosHalf = 1.0;
    for (const glm::dvec3& d : dirs) cosHalf = std::min(cosHalf, glm::dot(axis, d));
    // Opened by a hair for the float evaluation of the axis and the angle.
    const double angle = std::acos(std::clamp(cosHalf, -1.0, 1.0)) + 1e-5;
    ConeFrame c;
    c.apex = glm::vec3(eye);
    c.axis = glm::vec3(axis);
    c.cosHalf = static_cast<float>(std::cos(angle));
    c.sinHalf = static_cast<float>(std::sin(angle));
    c.slack = 2.0f * f.slack;  // the plane tests' rounding slack, twice: the cone's few more operations
    c.usable = angle <= kMaxConeHalfAngle;
    return c;
}

float paperOctantRadius(const Frustum& f) {
    const glm::dvec3 center = f.pose.position + f.pose.forward() * midDepthOf(f.projection);
    double nearest = DBL_MAX;
    for (const auto& p : f.exactPlanes) nearest = std::min(nearest, -(glm::dot(glm::dvec3(p), center) + p.w));
    return static_cast<float>(nearest);
}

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
            // The p-vertex takes the box maximum on an axis where the normal is >= 0 (section 2.2).
            const bool pMax = f.planes[p].n[a] >= 0.0f;
            r.pIndex[a] = static_cast<uint8_t>(a + (pMax ? 3 : 0));
            r.nIndex[a] = static_cast<uint8_t>(a + (pMax ? 0 : 3));
        }
        r.id = static_cast<uint8_t>(p);
        r.bit = static_cast<uint8_t>(1u << p);
        fr.d[p] = r.d;
        fr.byId[p] = r;
    }
    for (int cached = 0; cached <= kPlaneCount; ++cached) {
        int k = 0;
        if (cached < kPlaneCount) fr.ordered[cached][k++] = rec[cached];
        for (uint8_t p : baseOrder)
            if (p != cached) fr.ordered[cached][k++] = rec[p];
    }
    fr.octantUsable = withOctant && f.projection.symmetric();
    if (fr.octantUsable) fr.octant = prepareOctantFrame(f);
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
}

}  // namespace vfc
