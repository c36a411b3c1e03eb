#pragma once
// Orientation helpers shared by the controllers, the generators and path sampling. World up is
// +Y (glTF). Yaw turns about world +Y (positive: to the left, seen from above), pitch about the
// camera's right axis (positive: looking up); yaw 0, pitch 0 looks down world -Z.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <numbers>

namespace vfc {

inline constexpr glm::dvec3 kWorldUp{0.0, 1.0, 0.0};
// Interactive controllers stop pitch one degree short of straight up or down, where yaw about
// world up would spin the view about its own axis.
inline constexpr double kMaxPitch = 89.0 * std::numbers::pi / 180.0;

// Roll-free orientation: angleAxis(yaw, +Y) * angleAxis(pitch, +X).
[[nodiscard]] glm::dquat orientationFromYawPitch(double yaw, double pitch);

struct YawPitch {
    double yaw = 0.0, pitch = 0.0;
};
// The yaw and pitch of the view direction of `q` (its roll is dropped). Looking straight up or
// down, yaw is taken from the camera's up vector instead so that it stays meaningful.
[[nodiscard]] YawPitch yawPitchOf(const glm::dquat& q);

// Yaw that looks along the horizontal part of `direction`.
[[nodiscard]] double yawTowards(const glm::dvec3& direction);

// Shortest-arc slerp from a to b, computed as a * (a^-1 b)^u, so that when a^-1 b is a rotation
// about one camera axis every interpolated step is too. Returns a exactly when a == b (pure
// translations stay bit-for-bit pure) and b exactly at u == 1.
[[nodiscard]] glm::dquat slerpShortest(const glm::dquat& a, const glm::dquat& b, double u);

// Angle (radians, in [0, pi]) of the rotation from a to b.
[[nodiscard]] double rotationAngle(const glm::dquat& a, const glm::dquat& b);

}  // namespace vfc
