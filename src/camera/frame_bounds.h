#pragma once
// "Frame the model" (F): a camera pose that shows a whole box, and near/far planes that hold it.

#include "vfc/math/camera_pose.h"

namespace vfc {

struct FramedView {
    CameraPose pose;
    double distance = 0.0;  // from the eye to the box centre (an orbit controller's distance)
    double nearDist = 0.1, farDist = 1000.0;
};

// Keeps `orientation` and backs the camera away from `center` along the view axis until the
// sphere lies inside the symmetric frustum of `fovY` (radians, full vertical) and `aspect`
// (width / height), both the vertical and the horizontal field of view, with a small margin;
// nearDist/farDist bracket the sphere. A radius of 0 is framed as 1e-3.
[[nodiscard]] FramedView frameSphere(const glm::dvec3& center, double radius, const glm::dquat& orientation,
                                     double fovY, double aspect);

// frameSphere for the sphere around [boxMin, boxMax] (centre and half diagonal).
[[nodiscard]] FramedView frameBounds(const glm::dvec3& boxMin, const glm::dvec3& boxMax,
                                     const glm::dquat& orientation, double fovY, double aspect);

}  // namespace vfc
