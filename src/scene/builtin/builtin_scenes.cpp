#include "scene/builtin_scenes.h"

#include "scene/builtin/builtin_generators.h"

#include <array>

namespace vfc {
namespace {

struct Generator {
    std::string_view name;
    void (*make)(uint64_t seed, Scene& out);
};

constexpr std::array<Generator, 4> kGenerators = {{
    {"factory", makeFactoryScene},
    {"cell", makeCellScene},
    {"shopfloor", makeShopfloorScene},
    {"city", makeCityScene},
}};

}  // namespace

std::vector<std::string_view> builtinSceneNames() {
    std::vector<std::string_view> names;
    for (const Generator& g : kGenerators) names.push_back(g.name);
    return names;
}

bool makeBuiltinScene(std::string_view name, uint64_t seed, Scene& out) {
    for (const Generator& g : kGenerators)
        if (g.name == name) {
            g.make(seed, out);
            return true;
        }
    return false;
}

}  // namespace vfc
