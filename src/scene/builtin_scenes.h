#pragma once
// The built-in procedural scenes (deterministic from a seed): the paper's three factory cases and
// a city for growth measurements. Implemented in src/scene/builtin/.

#include "vfc/scene/scene.h"

#include <cstdint>
#include <optional>
#include <utility>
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

// The scaling study's scenes (`vfcview bench --scaling`), grown to about `leaves` leaves: the city
// in whole blocks of 50 leaves (a square of round(sqrt(leaves / 50)) blocks a side; the built-in
// city is 128), or that many random boxes as densely spread under a binary Morton hierarchy.
enum class ScalingFamily : uint8_t { City, RandomBoxes };
inline constexpr std::pair<ScalingFamily, std::string_view> kScalingFamilyNames[] = {
    {ScalingFamily::City, "city"}, {ScalingFamily::RandomBoxes, "boxes"}};
inline constexpr std::string_view kScalingFamilyList = "city, boxes";  // kScalingFamilyNames, for messages
[[nodiscard]] std::optional<ScalingFamily> parseScalingFamily(std::string_view name);
[[nodiscard]] std::string_view scalingFamilyName(ScalingFamily f);
void makeScalingScene(ScalingFamily family, uint64_t leaves, uint64_t seed, Scene& out);

}  // namespace vfc
