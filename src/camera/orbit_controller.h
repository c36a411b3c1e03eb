#pragma once
// Orbit navigation around a target point: left drag rotates (yaw about world up, pitch clamped),
// middle drag or Shift + left drag pans the target in the view plane, the wheel dollies toward
// or away from the target. Roll is always zero.

#include "camera/input_state.h"
#include "vfc/math/camera_pose.h"

namespace vfc {

class OrbitController {
public:
    static constexpr double kDollyFactor = 0.85;  // distance multiplier per wheel notch forward

    void update(const InputState& in);

    [[nodiscard]] CameraPose pose() const;
    // Keeps the view of `p`, orbiting the point `distance` ahead of it.
    void setPose(const CameraPose& p, double distance);
    [[nodiscard]] glm::dvec3 target() const { return target_; }
    [[nodiscard]] double distance() const { return distance_; }

    double rotateSensitivity = 0.005;  // radians per pixel
    double panSensitivity = 0.0015;    // target movement per pixel, as a fraction of the distance

private:
    glm::dvec3 target_{0.0};
    double distance_ = 10.0;
    double yaw_ = 0.0, pitch_ = 0.0;
};

}  // namespace vfc
