#pragma once
// Fly navigation (Blender/Unreal style): hold the right button to look, W/S/A/D move along the
// view direction and sideways, E/Q along world up, Shift x4, Alt x0.25, the wheel scales the
// speed. Yaw turns about world up, pitch is clamped short of straight up/down so the view never
// flips, roll is always zero.

#include "camera/input_state.h"
#include "vfc/math/camera_pose.h"

namespace vfc {

class FlyController {
public:
    static constexpr double kFastFactor = 4.0, kSlowFactor = 0.25;
    static constexpr double kWheelFactor = 1.25;  // speed multiplier per wheel notch

    void update(const InputState& in);

    [[nodiscard]] CameraPose pose() const;
    // Takes position and view direction from `p` (its roll is dropped).
    void setPose(const CameraPose& p);

    [[nodiscard]] double speed() const { return speed_; }  // units per second
    void setSpeed(double unitsPerSecond);
    double lookSensitivity = 0.003;  // radians per pixel

private:
    glm::dvec3 position_{0.0};
    double yaw_ = 0.0, pitch_ = 0.0;
    double speed_ = 2.0;
};

}  // namespace vfc
