#include "camera/fly_controller.h"

#include <algorithm>
#include <cmath>

#include "camera/orientation.h"

namespace vfc {
namespace {

// Speeds outside this range are typos of the wheel, not navigation.
constexpr double kMinSpeed = 1e-4, kMaxSpeed = 1e6;

}  // namespace

void FlyController::update(const InputState& in) {
    if (in.rightButton) {
        yaw_ -= in.mouseDelta.x * lookSensitivity;  // mouse right turns right (negative yaw)
        pitch_ = std::clamp(pitch_ - in.mouseDelta.y * lookSensitivity, -kMaxPitch, kMaxPitch);
    }
    if (in.wheel != 0.0) setSpeed(speed_ * std::pow(kWheelFactor, in.wheel));

    const CameraPose p = pose();
    const auto axis = [](bool plus, bool minus) {
        return (plus ? 1.0 : 0.0) - (minus ? 1.0 : 0.0);
    };
    const glm::dvec3 move = p.forward() * axis(in.forward, in.back) +
                            p.right() * axis(in.right, in.left) + kWorldUp * axis(in.up, in.down);
    const double len = glm::length(move);
    if (len == 0.0 || in.dt <= 0.0) return;
    double factor = 1.0;
    if (in.shift) factor *= kFastFactor;
    if (in.alt) factor *= kSlowFactor;
    // Normalized so that moving diagonally is not faster than moving straight.
    position_ += move / len * (speed_ * factor * in.dt);
}

CameraPose FlyController::pose() const {
    return CameraPose{position_, orientationFromYawPitch(yaw_, pitch_)};
}

void FlyController::setPose(const CameraPose& p) {
    position_ = p.position;
    const YawPitch yp = yawPitchOf(p.orientation);
    yaw_ = yp.yaw;
    pitch_ = std::clamp(yp.pitch, -kMaxPitch, kMaxPitch);
}

void FlyController::setSpeed(double unitsPerSecond) {
    speed_ = std::clamp(unitsPerSecond, kMinSpeed, kMaxSpeed);
}

}  // namespace vfc
