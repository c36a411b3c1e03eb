#pragma once
// The built-in procedural scenes (deterministic from a seed): the paper's three factory cases and
// a city for growth measurements. Implemented in src/scene/builtin/.

#include "vfc/scene/scene.h"

#include <cstdint>
#include <string_view>
#include <vector>

namespace vfc {

inline constexpr std::string_view kDefaultSceneName = "factory";
inline constexpr uint64_t kDefaultSceneSeed = 1;

struct BuiltinSceneInfo {
    std::string_view name;
    std::string_view description;  // one line, for `vfcview --list-scenes`
};

// "factory", "cell", "shopfloor", "city".
[[nodiscard]] std::vector<std::string_view> builtinSceneNames();
[[nodiscard]] std::vector<BuiltinSceneInfo> builtinScenes();
// Fills `out` and returns true when `name` is a built-in scene; false (out untouched) otherwise.
bool makeBuiltinScene(std::string_view name, uint64_t seed, Scene& out);

}  // namespace vfc
