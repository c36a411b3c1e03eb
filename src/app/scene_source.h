#pragma once
// Scenes for the command line: a built-in name or a .gltf/.glb path, through loadScene when the
// glTF importer is built into this binary, else built-in scenes only.

#include "camera/camera_path.h"
#include "scene/scene.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vfc {

[[nodiscard]] std::optional<std::string> loadCliScene(std::string_view nameOrPath, Scene& out,
                                                      std::vector<std::string>& warnings);

// Where to look from when no camera path is given: the scene's first viewpoint, or (a scene
// without cameras) the whole model framed from above one corner for a view of `aspect`
// (width / height): the sphere around the root bounding box inside both the vertical and the
// horizontal field of view, looking at its centre, near/far from its size (what F does).
[[nodiscard]] Viewpoint defaultViewpoint(const Scene& scene, HierarchyKind kind, double aspect);

// FNV-1a of the scene's vertex and index data (the summary's scene hash).
[[nodiscard]] uint64_t sceneGeometryHash(const Scene& scene);

}  // namespace vfc
