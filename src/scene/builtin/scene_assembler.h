#pragma once
// Collects the geometry, materials, transforms and authored tree (hall -> zones -> lines ->
// machines -> parts) of a built-in scene, then fills a Scene. Each part is one DrawItem and one
// hierarchy leaf whose volumes are fitted to the part's world-space vertices.

#include "scene/builtin/mesh_builder.h"
#include "vfc/scene/hierarchy_builder.h"
#include "vfc/scene/scene.h"

#include <functional>
#include <string>
#include <string_view>
#include <unordered_map>

namespace vfc {

class SceneAssembler {
public:
    using MeshId = uint32_t;
    static constexpr int32_t kRoot = 0;

    SceneAssembler();  // creates the root group (handle kRoot)

    uint32_t material(std::string_view name, const glm::vec4& baseColor);
    // Geometry shared by every part that names `key`; `build` runs only on the first request, so
    // it must not draw from a scene's random generator (the sequence would depend on caching).
    MeshId mesh(const std::string& key, const std::function<void(MeshBuilder&)>& build);
    uint32_t transform(const glm::mat4& localToWorld);
    int32_t group(int32_t parent);
    void part(int32_t parent, MeshId mesh, uint32_t material, uint32_t transform);
    // A joint of the scene's animation (parents first); returns its index, for children's `parent`.
    int32_t joint(const Joint& j);
    // A camera at `eye` looking towards `target` with +Y up.
    void viewpoint(std::string name, const glm::vec3& eye, const glm::vec3& target, double farDist);

    // Moves everything into `out` (replacing its contents) and builds the authored hierarchy.
    void finish(std::string_view name, Scene& out);

private:
    struct MeshRange {
        uint32_t firstIndex, indexCount, baseVertex, vertexCount;
    };
    Scene scene_;
    HierarchyBuilder builder_;
    std::vector<MeshRange> meshes_;
    std::unordered_map<std::string, MeshId> meshByKey_;
    std::vector<glm::vec3> scratch_;
};

}  // namespace vfc
