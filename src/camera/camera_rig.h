#pragma once
// The viewer's camera: fly and orbit controllers sharing one pose (Tab switches without a jump),
// framing a box (F) and going back to a home pose (Home).

#include "camera/fly_controller.h"
#include "camera/frame_bounds.h"
#include "camera/orbit_controller.h"

namespace vfc {

enum class NavigationMode : uint8_t { Fly, Orbit };

class CameraRig {
public:
    void update(const InputState& in);

    [[nodiscard]] CameraPose pose() const {
        return mode_ == NavigationMode::Fly ? fly_.pose() : orbit_.pose();
    }
    void setPose(const CameraPose& p);

    [[nodiscard]] NavigationMode mode() const { return mode_; }
    void setMode(NavigationMode m);
    void toggleMode() {
        setMode(mode_ == NavigationMode::Fly ? NavigationMode::Orbit : NavigationMode::Fly);
    }

    // Frames the box keeping the current view direction; the orbit target becomes its centre and
    // the fly speed scales with its size (crossing it in about ten seconds). Returns the
    // suggested near/far planes.
    FramedView frame(const glm::dvec3& boxMin, const glm::dvec3& boxMax, double fovY,
                     double aspect);

    void setHome(const CameraPose& p) { home_ = p; }
    void reset() { setPose(home_); }

    [[nodiscard]] FlyController& fly() { return fly_; }
    [[nodiscard]] OrbitController& orbit() { return orbit_; }

private:
    FlyController fly_;
    OrbitController orbit_;
    NavigationMode mode_ = NavigationMode::Fly;
    CameraPose home_;
};

}  // namespace vfc
