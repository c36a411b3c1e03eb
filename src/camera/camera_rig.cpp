#include "camera/camera_rig.h"

#include <algorithm>

namespace vfc {

void CameraRig::update(const InputState& in) {
    if (mode_ == NavigationMode::Fly)
        fly_.update(in);
    else
        orbit_.update(in);
}

void CameraRig::setPose(const CameraPose& p) {
    fly_.setPose(p);
    orbit_.setPose(p, orbit_.distance());
}

void CameraRig::setMode(NavigationMode m) {
    if (m == mode_) return;
    // The new controller starts where the old one left the camera.
    const CameraPose p = pose();
    if (m == NavigationMode::Fly)
        fly_.setPose(p);
    else
        orbit_.setPose(p, orbit_.distance());
    mode_ = m;
}

FramedView CameraRig::frame(const glm::dvec3& boxMin, const glm::dvec3& boxMax, double fovY,
                            double aspect) {
    const FramedView v = frameBounds(boxMin, boxMax, pose().orientation, fovY, aspect);
    fly_.setPose(v.pose);
    fly_.setSpeed(std::max(glm::length(boxMax - boxMin), 1e-3) / 10.0);
    orbit_.setPose(v.pose, v.distance);
    return v;
}

}  // namespace vfc
