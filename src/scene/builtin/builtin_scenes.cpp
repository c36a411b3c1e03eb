#include "scene/builtin_scenes.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "scene/builtin/builtin_generators.h"

namespace vfc {
namespace {

struct Generator {
    BuiltinSceneInfo info;
    void (*make)(uint64_t seed, Scene& out);
};

constexpr std::array<Generator, 4> kGenerators = {{
    {{"factory",
      "case 1 of the paper: a car-factory shop floor, ~184,000 polygons in ~3,800 nodes (the "
      "default)"},
     makeFactoryScene},
    {{"cell", "case 2 of the paper: a robot welding cell, ~167,000 polygons in ~188 nodes"},
     makeCellScene},
    {{"shopfloor", "case 3 of the paper: a smaller shop floor, ~52,000 polygons in ~1,274 nodes"},
     makeShopfloorScene},
    {{"city", "growth measurements: 16 x 16 districts of city blocks, 1,097,985 nodes"},
     makeCityScene},
}};

}  // namespace

std::vector<std::string_view> builtinSceneNames() {
    std::vector<std::string_view> names;
    for (const Generator& g : kGenerators) names.push_back(g.info.name);
    return names;
}

std::vector<BuiltinSceneInfo> builtinScenes() {
    std::vector<BuiltinSceneInfo> infos;
    for (const Generator& g : kGenerators) infos.push_back(g.info);
    return infos;
}

bool makeBuiltinScene(std::string_view name, uint64_t seed, Scene& out) {
    for (const Generator& g : kGenerators)
        if (g.info.name == name) {
            g.make(seed, out);
            return true;
        }
    return false;
}

std::optional<ScalingFamily> parseScalingFamily(std::string_view name) {
    for (const auto& [family, n] : kScalingFamilyNames)
        if (n == name) return family;
    return std::nullopt;
}

std::string_view scalingFamilyName(ScalingFamily f) {
    for (const auto& [family, n] : kScalingFamilyNames)
        if (family == f) return n;
    return "city";
}

void makeScalingScene(ScalingFamily family, uint64_t leaves, uint64_t seed, Scene& out) {
    constexpr uint64_t kMaxLeaves = uint64_t{1} << 30;  // 2n - 1 node indices stay inside uint32
    const uint64_t n = std::clamp<uint64_t>(leaves, 1, kMaxLeaves);
    if (family == ScalingFamily::RandomBoxes) {
        makeRandomBoxesScene(seed, static_cast<uint32_t>(n), out);
        return;
    }
    constexpr double kLeavesPerBlock = 50.0;
    const int blocks = std::max(1, static_cast<int>(std::lround(std::sqrt(static_cast<double>(n) / kLeavesPerBlock))));
    makeCityOfBlocks(seed, blocks, out);
}

}  // namespace vfc
