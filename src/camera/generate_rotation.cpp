// `rotation` navigation: stand at one spot and look around. Every step rotates about exactly one
// camera axis (TR coherency's rotation case): turns about the camera's up axis while level,
// looks up and back down about its right axis, and occasional rolls about its view axis and back.
#include <numbers>

#include "camera/generator_support.h"
#include "camera/orientation.h"

namespace vfc::gen {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

CameraPath generateRotation(const PathRequest& r) {
    SplitMix64 rng(r.seed ^ 0x726F746174696F6Eull);  // "rotation"
    const SceneFrame s = sceneFrame(r);
    const CameraPose start = standingStart(r, s, rng);

    PathBuilder b(start, r.frames);
    const glm::dvec3 up(0, 1, 0), right(1, 0, 0), view(0, 0, 1);
    while (!b.full()) {
        const double pick = rng.uniform();
        if (pick < 0.55) {  // turn left or right
            const double angle = rng.signedUniform(30, 150) * kDeg;
            b.rotateLocal(up, angle, rng.uniform(25, 90) * kDeg);
        } else if (pick < 0.85) {  // look up or down, then back to level
            const double a = rng.signedUniform(10, 35) * kDeg;
            b.rotateLocal(right, a, rng.uniform(20, 60) * kDeg);
            b.rotateLocal(right, -a, rng.uniform(20, 60) * kDeg);
        } else {  // tilt the head and back
            const double a = rng.signedUniform(5, 20) * kDeg;
            b.rotateLocal(view, a, rng.uniform(15, 40) * kDeg);
            b.rotateLocal(view, -a, rng.uniform(15, 40) * kDeg);
        }
    }
    return b.take();
}

}  // namespace vfc::gen
