#pragma once
// Scenes for the command line: a built-in name or a .gltf/.glb path (loadScene with the
// defaults), and the scene hash the run summaries record.

#include "vfc/scene/scene.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vfc {

[[nodiscard]] std::optional<std::string> loadCliScene(std::string_view nameOrPath, Scene& out,
                                                      std::vector<std::string>& warnings);

// FNV-1a of the scene's vertex and index data (the summary's scene hash).
[[nodiscard]] uint64_t sceneGeometryHash(const Scene& scene);

}  // namespace vfc
