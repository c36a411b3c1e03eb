#pragma once
// One entry point for every scene source: a built-in name or a .gltf/.glb path.
// Its own library (vfc_scene_loader), over the importer and the built-in generators.

#include "vfc/scene/scene.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vfc {

struct SceneLoadOptions {
    uint64_t seed = 1;  // built-in scenes only
};

// Loads `nameOrPath` into `out`. Returns an error line naming the file and the reason on failure
// (fatal problems); recoverable problems are appended to `warnings` and the scene loads.
[[nodiscard]] std::optional<std::string> loadScene(std::string_view nameOrPath, const SceneLoadOptions& options,
                                                   Scene& out, std::vector<std::string>& warnings);

// What loadScene would refuse before reading anything: a name that is no built-in scene and no
// .gltf/.glb file that exists. For a command that loads several scenes one after the other (the
// bench): a typo in the last is reported before the first is measured.
[[nodiscard]] std::optional<std::string> sceneNameError(std::string_view nameOrPath);

}  // namespace vfc
