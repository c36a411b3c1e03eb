#include "app/common/scene_source.h"

#include "app/common/fnv_hash.h"
#include "scene/loader/scene_loader.h"

namespace vfc {

std::optional<std::string> loadCliScene(std::string_view nameOrPath, Scene& out, std::vector<std::string>& warnings) {
    return loadScene(nameOrPath, SceneLoadOptions{}, out, warnings);
}

uint64_t sceneGeometryHash(const Scene& scene) {
    const auto* v = reinterpret_cast<const unsigned char*>(scene.vertices.data());
    const auto* i = reinterpret_cast<const unsigned char*>(scene.indices.data());
    const uint64_t h = fnv1a({v, scene.vertices.size() * sizeof(Vertex)});
    return fnv1a({i, scene.indices.size() * sizeof(uint32_t)}, h);
}

}  // namespace vfc
