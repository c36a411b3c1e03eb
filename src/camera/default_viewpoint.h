#pragma once
// The view a scene opens with when no camera path is given: the same for the viewer, the
// headless capture and the bench (which culls a given path as the capture renders it).

#include "vfc/scene/scene.h"

namespace vfc {

// Where to look from when no camera path is given: the scene's first viewpoint, or (a scene
// without cameras) the whole model framed from above one corner for a view of `aspect`
// (width / height): the sphere around the root bounding box inside both the vertical and the
// horizontal field of view, looking at its centre, near/far from its size (what F does).
[[nodiscard]] Viewpoint defaultViewpoint(const Scene& scene, HierarchyKind kind, double aspect);


}  // namespace vfc
