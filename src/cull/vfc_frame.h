#pragma once
// What the paper's culler precomputes once per frame from the frustum: plane data with the
// rounding slack folded into the offsets, plane orders for plane-coherency, octant plane lists and
// geometry, n/p-vertex indices, and the TR-coherency motion frame.

#include "cull/temporal_coherence.h"
#include "vfc/math/frustum.h"

#include <array>
#include <cstdint>

namespace vfc {

// Index 6 in the order tables means "no cached plane".
inline constexpr uint8_t kNoPlane = 6;

// One plane as the node test reads it: normal, offsets with the slack folded in, n/p-vertex
// indices, and its index (for the caches). Laid out per test order so the loop walks memory
// sequentially instead of indexing plane arrays through an order table.
struct PlaneRecord {
    glm::vec3 n;
    float dOut;  // d - slack: OUTSIDE when min(n.x) + dOut > 0
    float dIn;   // d + slack: inside the plane when max(n.x) + dIn <= 0
    float d;     // d itself (TR distances)
    uint8_t nIndex[3], pIndex[3];  // into a box stored as {min.x, min.y, min.z, max.x, max.y, max.z}
    uint8_t id;
    uint8_t bit;  // 1 << id
};

// Octant test (section 2.1.3), symmetric frusta only: the frustum centre, the view axes, and the
// depths that bound which volumes its three outer planes may classify alone.
struct OctantFrame {
    glm::vec3 center{0.0f};
    glm::vec3 rightAxis{0.0f}, upAxis{0.0f}, forwardAxis{0.0f};
    float midDepth = 0.0f;   // distance of `center` from the eye along the view axis
    float halfDepth = 0.0f;  // (far - near) / 2
    // A non-spherical BV whose bounding sphere (c, r) lies in an octant may be classified by the
    // three outer planes of that octant alone when r <= halfDepth and
    // r <= radiusSlope * depth(c), depth(c) = distance of c from the eye along the view axis.
    // Derivation: docs/culling.md "Octant test: when it is valid".
    float radiusSlope = 0.0f;
};

// The cone around the frustum (Shene), apex at the eye: a bounding sphere (c, r) is outside it,
// and so outside the frustum, when |v x axis| cos - (v . axis) sin > r + slack, v = c - apex. That
// expression is the distance to the cone's side, and no more than the true distance behind the
// apex, so the test is conservative everywhere (docs/culling.md "Section 5's variants").
// Only a convex cone has that property: a frustum wider than kMaxConeHalfAngle from its axis (a
// far off-axis projection) gets no cone, and the pre-test is skipped.
struct ConeFrame {
    glm::vec3 apex{0.0f}, axis{0.0f};
    float cosHalf = 0.0f, sinHalf = 1.0f;
    float slack = 0.0f;
    bool usable = false;
};
inline constexpr double kMaxConeHalfAngle = 85.0 * 3.14159265358979323846 / 180.0;

struct VfcFrame {
    // ordered[cached] = the cached plane first, then the base order without it.
    std::array<std::array<PlaneRecord, kPlaneCount>, kPlaneCount + 1> ordered{};
    std::array<float, kPlaneCount> d{};  // by plane id, for TR
    // Octant test: octantOrdered[octant][cached] lists the planes to test (3, or 4 when the cached
    // plane is not an outer plane of the octant), octantCount the length.
    bool octantUsable = false;  // symmetric frustum only
    std::array<std::array<std::array<PlaneRecord, 4>, kPlaneCount + 1>, 8> octantOrdered{};
    std::array<std::array<uint8_t, kPlaneCount + 1>, 8> octantCount{};
    OctantFrame octant;  // filled only when octantUsable
    MotionFrame motion;
    std::array<PlaneRecord, kPlaneCount> byId{};  // the records by plane id (the near/far partner)
    ConeFrame cone;  // filled only with the `cone` option
};

// Performer's recommended order (section 2.1.2): left, right, near, far, top, bottom.
inline constexpr std::array<uint8_t, kPlaneCount> kPerformerPlaneOrder = {kLeft, kRight, kNear, kFar, kTop, kBottom};
// The frustum's own order (the `io` option): left, right, bottom, top, near, far.
inline constexpr std::array<uint8_t, kPlaneCount> kIndexPlaneOrder = {kLeft, kRight, kBottom, kTop, kNear, kFar};

// The smallest cone from the eye that holds the frustum's four far corners.
[[nodiscard]] ConeFrame prepareConeFrame(const Frustum& f);

// For a symmetric frustum.
[[nodiscard]] OctantFrame prepareOctantFrame(const Frustum& f);
// The paper's d: distance from the frustum centre to its nearest plane. For reports and tests
// only: it is not a safe bound for non-spherical volumes (see OctantFrame::radiusSlope).
[[nodiscard]] float paperOctantRadius(const Frustum& f);

// `withOctant`: also fill the octant tables (224 plane records; skipped when the octant test is
// off, since rebuilding them every frame is a fixed cost of its own).
void prepareVfcFrame(const Frustum& f, const std::array<uint8_t, kPlaneCount>& baseOrder, bool withOctant,
                     VfcFrame& out);

}  // namespace vfc
