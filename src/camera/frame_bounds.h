#pragma once
// "Frame the model" (F): a camera pose that shows a whole box, and near/far planes that hold it.

#include "math/camera_pose.h"

namespace vfc {

struct FramedView {
    CameraPose pose;
    double distance = 0.0;  // from the eye to the box centre (an orbit controller's distance)
    double nearDist = 0.1, farDist = 1000.0;
};

// Keeps `orientation` and backs the camera away from the centre of [boxMin, boxMax] until the
// box's bounding sphere lies inside the symmetric frustum of `fovY` (radians, full vertical) and
// `aspect` (width / height), with a small margin; nearDist/farDist bracket the sphere. A box of
// zero size is framed as a small sphere around it.
[[nodiscard]] FramedView frameBounds(const glm::dvec3& boxMin, const glm::dvec3& boxMax,
                                     const glm::dquat& orientation, double fovY, double aspect);

}  // namespace vfc
