#include "vfc/scene/scene_motion.h"

namespace vfc {

SceneMotion::SceneMotion(const Scene& scene, HierarchyKind kind)
    : scene_(&scene),
      h_(scene.hierarchy(kind)),
      moved_(scene.animation.animatedTransforms()),
      refitter_(scene, h_, moved_),
      transforms_(scene.transforms) {}

std::span<const uint32_t> SceneMotion::poseAt(double seconds) {
    seconds_ = seconds;
    scene_->animation.pose(seconds, transforms_, frames_);
    return refitter_.refit(transforms_, h_.bvh);
}

}  // namespace vfc
