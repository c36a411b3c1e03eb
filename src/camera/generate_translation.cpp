// `translation` navigation: slide along the route through the scene with a fixed orientation,
// so that every step is a pure translation (TR coherency's translation case).
#include <numbers>

#include "camera/camera_path.h"
#include "camera/generator_support.h"
#include "camera/orientation.h"

namespace vfc::gen {

CameraPath generateTranslation(const PathRequest& r) {
    SplitMix64 rng(r.seed ^ 0x7472616E736Cull);  // "transl"
    const SceneFrame s = sceneFrame(r);
    // A vertical bob, so that the camera translates along all three of its axes.
    const std::vector<glm::dvec3> route = walkRoute(s, r, rng, 0.25);

    // One orientation object copied into every keyframe: bit-identical by construction.
    glm::dquat orientation;
    if (r.start) {
        orientation = unitOrientation(r.start->orientation);
    } else {
        // Look roughly along the route, a little to one side and down, so that the motion has a
        // forward, a sideways and a vertical component in camera space.
        const double yaw = yawTowards(route.back() - route.front()) +
                           rng.uniform(-20, 20) * std::numbers::pi / 180;
        orientation = orientationFromYawPitch(yaw, rng.uniform(-10, 0) * std::numbers::pi / 180);
    }

    CameraPath path;
    path.keys.reserve(route.size());
    for (size_t i = 0; i < route.size(); ++i)
        path.keys.push_back(frameAt(i, CameraPose{route[i], orientation}));
    return path;
}

}  // namespace vfc::gen
