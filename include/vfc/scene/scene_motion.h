#pragma once
// Plays a scene's animation for a frame loop (--animate in the capture and the viewer): poses the
// joints at a time, refits a copy of one of the scene's hierarchies, and says what changed: the
// transforms (for the renderer's matrices) and the nodes (for Culler::volumesChanged and the
// occluders). The scene itself stays at rest. docs/culling.md "Moving objects".

#include "vfc/scene/hierarchy_refit.h"
#include "vfc/scene/scene.h"

#include <span>
#include <vector>

namespace vfc {

class SceneMotion {
public:
    // Keeps a reference to `scene`, which must outlive the motion; the hierarchy is copied.
    SceneMotion(const Scene& scene, HierarchyKind kind);

    // Poses the joints at `seconds` and refits every volume of the copy. Returns the nodes whose
    // volumes changed, ascending.
    std::span<const uint32_t> poseAt(double seconds);

    // The hierarchy refit to the latest pose (at rest before the first): cull and draw this one.
    [[nodiscard]] const SceneHierarchy& hierarchy() const { return h_; }
    // Every one of the scene's transforms at the latest pose.
    [[nodiscard]] const std::vector<glm::mat4>& transforms() const { return transforms_; }
    // The transforms the animation writes, ascending.
    [[nodiscard]] std::span<const uint32_t> movedTransforms() const { return moved_; }
    [[nodiscard]] std::span<const uint32_t> changedNodes() const { return refitter_.changedNodes(); }
    [[nodiscard]] double seconds() const { return seconds_; }

private:
    const Scene* scene_;
    SceneHierarchy h_;
    std::vector<uint32_t> moved_;
    HierarchyRefitter refitter_;
    std::vector<glm::mat4> transforms_, frames_;
    double seconds_ = 0.0;
};

}  // namespace vfc
