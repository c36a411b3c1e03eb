#include "scene/builtin_scenes.h"

#include <array>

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

}  // namespace vfc
