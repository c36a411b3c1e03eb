#pragma once
// glTF cameras as viewpoints. Only perspective cameras become viewpoints: the culling frustum
// of the paper is a perspective one.

#include "vfc/scene/scene.h"

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

namespace tinygltf {
struct Camera;
}

namespace vfc {

// Why camera `index` cannot become a viewpoint (orthographic, invalid projection), or nothing.
// Such cameras are skipped with this as a warning.
[[nodiscard]] std::optional<std::string> unusableCamera(const tinygltf::Camera& camera, int index);

// The viewpoint of a usable camera placed by the node transform `world` (scale and shear are
// removed: a camera pose is rigid). Nothing when `world` has no usable orientation.
[[nodiscard]] std::optional<Viewpoint> cameraViewpoint(const tinygltf::Camera& camera, int index,
                                                       const glm::dmat4& world);

}  // namespace vfc
