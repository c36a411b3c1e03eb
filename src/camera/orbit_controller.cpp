#include "camera/orbit_controller.h"

#include <algorithm>
#include <cmath>

#include "camera/orientation.h"

namespace vfc {
namespace {

// Dollying into the target would make the orbit degenerate; stop just short of it.
constexpr double kMinDistance = 1e-3;

}  // namespace

void OrbitController::update(const InputState& in) {
    const bool pan = in.middleButton || (in.leftButton && in.shift);
    if (pan) {
        const CameraPose p = pose();
        // Dragging moves the scene with the mouse, so the target moves the other way.
        target_ += (-p.right() * in.mouseDelta.x + p.up() * in.mouseDelta.y) *
                   (panSensitivity * distance_);
    } else if (in.leftButton) {
        yaw_ -= in.mouseDelta.x * rotateSensitivity;
        pitch_ = std::clamp(pitch_ - in.mouseDelta.y * rotateSensitivity, -kMaxPitch, kMaxPitch);
    }
    if (in.wheel != 0.0)
        distance_ = std::max(kMinDistance, distance_ * std::pow(kDollyFactor, in.wheel));
}

CameraPose OrbitController::pose() const {
    CameraPose p;
    p.orientation = orientationFromYawPitch(yaw_, pitch_);
    p.position = target_ - p.forward() * distance_;
    return p;
}

void OrbitController::setPose(const CameraPose& p, double distance) {
    const YawPitch yp = yawPitchOf(p.orientation);
    yaw_ = yp.yaw;
    pitch_ = std::clamp(yp.pitch, -kMaxPitch, kMaxPitch);
    distance_ = std::max(kMinDistance, distance);
    target_ = p.position + orientationFromYawPitch(yaw_, pitch_) * glm::dvec3(0, 0, -1) * distance_;
}

}  // namespace vfc
