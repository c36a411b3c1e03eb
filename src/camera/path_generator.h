#pragma once
// Camera paths for the paper's four kinds of navigation (Assarsson & Moller 1999, section 4),
// deterministic from a seed: the same seed gives the same path bit for bit on every platform
// with IEEE doubles and the same libm.
//
// Every path has `frames` keyframes at t = i / 30 s (already evenly sampled: samplePath with the
// same frame count returns them unchanged), world +Y up, no fov_y. Per kind:
// - General: a walk through the scene from one end of its long horizontal axis to the other, at
//   eye height, weaving gently and looking around; every step both translates and rotates.
// - Random: a simulated user; segments of pure rotation, pure translation, combined motion and
//   pauses, each with its own speed and length.
// - Rotation: standing still and looking around; every step rotates about exactly one camera axis
//   (q_i = q_{i-1} * angleAxis(step, local axis)) and the position never changes bit for bit.
// - Translation: sliding through the scene on the general route; the orientation never changes
//   bit for bit.
// Pure steps are what TR coherency (section 2.1.5) exploits; see cull/temporal_coherence.h.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "camera/camera_path.h"
#include "vfc/math/camera_pose.h"

namespace vfc {

enum class NavigationKind : uint8_t { General, Random, Rotation, Translation };

[[nodiscard]] std::optional<NavigationKind> parseNavigationKind(std::string_view name);
[[nodiscard]] std::string_view navigationKindName(NavigationKind kind);
inline constexpr std::string_view kNavigationKindList = "general, random, rotation, translation";

inline constexpr double kGeneratedFrameTime = 1.0 / 30.0;

struct PathRequest {
    glm::dvec3 sceneMin{0.0}, sceneMax{0.0};  // the scene's world AABB (finite, min <= max)
    int frames = 300;                         // >= 2
    uint64_t seed = 1;
    // Where the path starts (e.g. the scene's first viewpoint). General and translation paths
    // then begin exactly here and blend onto their route; rotation and random paths stand here
    // with the viewpoint's heading (its pitch and roll dropped, so that turns stay level).
    std::optional<CameraPose> start;
};

// Why `r` cannot be generated (bad bounds, too few frames), or nothing.
[[nodiscard]] std::optional<std::string> pathRequestError(const PathRequest& r);

// Requires pathRequestError(r) to be empty.
[[nodiscard]] CameraPath generatePath(NavigationKind kind, const PathRequest& r);

}  // namespace vfc
