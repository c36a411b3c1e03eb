#pragma once
// A view frustum in world space: its exact description and its planes in float with the rounding
// slack that makes float plane tests conservative. Nothing here belongs to one culler: each
// culler derives what else it needs (view-space or clip-space data, octant geometry, n/p-vertex
// indices, TR bounds) once per frame from the exact description, in its own per-frame data.
//
// Conventions (docs/culling.md): six normalized planes n.x + d = 0 with outward normals, so a point is
// outside a plane when n.x + d > 0. Plane order: left, right, bottom, top, near, far.

#include "vfc/math/camera_pose.h"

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

    // Exact description, for reference tests, for the float planes below and for each culler's
    // per-frame data.
    std::array<glm::dvec4, kPlaneCount> exactPlanes{};  // (n, d), |n| = 1
    std::array<glm::dvec3, 8> exactCorners{};  // bit 0: right, bit 1: top, bit 2: far
    glm::dmat4 exactView{1.0};

    // Float plane data for the cullers. `slack` is a conservative bound on the float rounding of
    // any plane test over the scene's coordinate range: a culler reports OUTSIDE only when a
    // distance exceeds +slack and "inside a plane" only below -slack, so rounding can never turn
    // a visible object into a culled one (see coordinateBound in makeFrustum).
    std::array<Plane, kPlaneCount> planes{};
    float slack = 0.0f;
    float coordinateBound = 0.0f;  // the bound `slack` was sized for (exactly, as a double too)
};

// Builds the frustum. `coordinateBound` is the largest absolute coordinate of any bounding volume
// the cullers will test (CullHierarchy::coordinateBound); it sizes the rounding slack.
// Returns an error for a degenerate projection or pose.
[[nodiscard]] std::optional<std::string> makeFrustum(const CameraPose& pose, const Projection& projection,
                                                     float coordinateBound, Frustum& out);

}  // namespace vfc
