#pragma once
// A view frustum in world space with everything the cullers precompute once per frame.
//
// Conventions (culling.md): six normalized planes n.x + d = 0 with outward normals, so a point is
// outside a plane when n.x + d > 0. Plane order: left, right, bottom, top, near, far.

#include "math/camera_pose.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace vfc {

enum PlaneId : uint8_t { kLeft = 0, kRight = 1, kBottom = 2, kTop = 3, kNear = 4, kFar = 5 };
inline constexpr int kPlaneCount = 6;

struct Plane {
    glm::vec3 n{0.0f};
    float d = 0.0f;
};

struct Frustum {
    CameraPose pose;
    Projection projection;

    // Exact description, for reference tests and for deriving the float data below.
    std::array<glm::dvec4, kPlaneCount> exactPlanes{};  // (n, d), |n| = 1
    std::array<glm::dvec3, 8> exactCorners{};  // bit 0: right, bit 1: top, bit 2: far
    glm::dmat4 exactView{1.0};

    // Float plane data for the cullers. `slack` is a conservative bound on the float rounding of
    // any plane test over the scene's coordinate range: a culler reports OUTSIDE only when a
    // distance exceeds +slack and "inside a plane" only below -slack, so rounding can never turn
    // a visible object into a culled one (see coordinateBound in makeFrustum).
    std::array<Plane, kPlaneCount> planes{};
    std::array<glm::vec3, kPlaneCount> absNormal{};  // |n| per component, for centre/extent tests
    float slack = 0.0f;
    float coordinateBound = 0.0f;  // the bound `slack` was sized for
    // n/p-vertex selection (section 2.2): per plane, per axis, 1 when the p-vertex takes the box
    // maximum on that axis (n component >= 0); the n-vertex takes the other one.
    std::array<std::array<uint8_t, 3>, kPlaneCount> pVertexMax{};

    bool symmetric = false;
    // Octant test (section 2.1.3). The frustum centre, the view axes, and the half depth.
    glm::vec3 center{0.0f};
    glm::vec3 rightAxis{1, 0, 0}, upAxis{0, 1, 0}, forwardAxis{0, 0, -1};
    float midDepth = 0.0f;   // distance of `center` from the eye along the view axis
    float halfDepth = 0.0f;  // (far - near) / 2
    // The paper's d: distance from `center` to the nearest plane. Kept for reporting only; it is
    // not a safe bound for non-spherical volumes (see octantRadiusSlope).
    float paperOctantRadius = 0.0f;
    // A non-spherical BV whose bounding sphere (c, r) lies in an octant may be classified by the
    // three outer planes of that octant alone when r <= halfDepth and
    // r <= octantRadiusSlope * depth(c), depth(c) = distance of c from the eye along the view axis.
    // Derivation: README "Octant test: when it is valid".
    float octantRadiusSlope = 0.0f;

    // TR coherency: opening angles between left/right and bottom/top planes (radians).
    double horizontalOpening = 0.0, verticalOpening = 0.0;
    double farCornerDistance = 0.0;  // eye to the farthest frustum corner
};

// Builds the frustum. `coordinateBound` is the largest absolute coordinate of any bounding volume
// the cullers will test (CullHierarchy::coordinateBound); it sizes the rounding slack.
// Returns an error for a degenerate projection or pose.
[[nodiscard]] std::optional<std::string> makeFrustum(const CameraPose& pose, const Projection& projection,
                                                     float coordinateBound, Frustum& out);

}  // namespace vfc
