#pragma once
// `vfcview export-gltf`: a scene as binary glTF 2.0. One glTF node per hierarchy node (groups keep
// the authored tree; a leaf carries its draw item's mesh and transform matrix), one mesh per
// distinct geometry range and material, materials with their base colour factor.
// Textures are not exported (the built-in scenes have none).

#include "vfc/scene/scene.h"

#include <string>

namespace vfc {

// The .glb file's bytes.
[[nodiscard]] std::string sceneToGlb(const Scene& scene);

}  // namespace vfc
