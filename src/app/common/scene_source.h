#pragma once
// Scenes for the command line: a built-in name or a .gltf/.glb path (loadScene with the
// defaults), whether it has the hierarchy asked for, and the scene hash the run summaries record.

#include "vfc/scene/scene.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vfc {

[[nodiscard]] std::optional<std::string> loadCliScene(std::string_view nameOrPath, Scene& out,
                                                      std::vector<std::string>& warnings);

// Why `kind` cannot be culled in `scene`, or nothing: a scene without a rebuilt hierarchy (the
// built-in ones) has no tree to give for --hierarchy rebuilt, and silently culling its authored
// one would report another tree's numbers under the name asked for.
[[nodiscard]] std::optional<std::string> missingHierarchy(const Scene& scene, HierarchyKind kind);

// FNV-1a of the scene's vertex and index data (the summary's scene hash).
[[nodiscard]] uint64_t sceneGeometryHash(const Scene& scene);

}  // namespace vfc
