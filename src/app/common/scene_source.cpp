#include "app/common/scene_source.h"

#include "app/common/fnv_hash.h"
#include "scene/loader/scene_loader.h"

namespace vfc {

std::optional<std::string> loadCliScene(std::string_view nameOrPath, Scene& out, std::vector<std::string>& warnings) {
    return loadScene(nameOrPath, SceneLoadOptions{}, out, warnings);
}

std::optional<std::string> missingHierarchy(const Scene& scene, HierarchyKind kind) {
    if (kind != HierarchyKind::Rebuilt || scene.hasRebuilt()) return std::nullopt;
    return scene.source + ": no rebuilt hierarchy to cull (the built-in scenes have only their authored one; a glTF "
                          "file has both)";
}

uint64_t sceneGeometryHash(const Scene& scene) {
    const auto* v = reinterpret_cast<const unsigned char*>(scene.vertices.data());
    const auto* i = reinterpret_cast<const unsigned char*>(scene.indices.data());
    const uint64_t h = fnv1a({v, scene.vertices.size() * sizeof(Vertex)});
    return fnv1a({i, scene.indices.size() * sizeof(uint32_t)}, h);
}

}  // namespace vfc
