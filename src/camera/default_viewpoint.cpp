#include "camera/default_viewpoint.h"

#include "camera/frame_bounds.h"

namespace vfc {

Viewpoint defaultViewpoint(const Scene& scene, HierarchyKind kind, double aspect) {
    if (!scene.viewpoints.empty()) return scene.viewpoints.front();
    Viewpoint v;
    v.name = "fitted";
    const CullHierarchy& h = scene.hierarchy(kind).bvh;
    if (h.nodeCount() == 0 || h.aabb[0].empty() || !isFinite(h.aabb[0])) return v;
    const glm::dvec3 dir = glm::normalize(glm::dvec3(-1.0, -0.7, -1.0));  // looking down into the scene
    const FramedView f = frameBounds(glm::dvec3(h.aabb[0].min), glm::dvec3(h.aabb[0].max),
                                     glm::quatLookAtRH(dir, glm::dvec3(0, 1, 0)), v.fovY, aspect);
    v.pose = f.pose;
    v.nearDist = f.nearDist;
    v.farDist = f.farDist;
    return v;
}

}  // namespace vfc
