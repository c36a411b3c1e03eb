#include "app/scene_source.h"

#include "app/fnv_hash.h"
#include "camera/frame_bounds.h"

#if defined(VFC_HAVE_SCENE_LOADER)
#include "scene/scene_loader.h"
#elif defined(VFC_HAVE_BUILTIN_SCENES)
#include "scene/builtin_scenes.h"
#endif


namespace vfc {

std::optional<std::string> loadCliScene(std::string_view nameOrPath, Scene& out, std::vector<std::string>& warnings) {
#if defined(VFC_HAVE_SCENE_LOADER)
    return loadScene(nameOrPath, SceneLoadOptions{}, out, warnings);
#elif defined(VFC_HAVE_BUILTIN_SCENES)
    (void)warnings;
    if (makeBuiltinScene(nameOrPath, kDefaultSceneSeed, out)) return std::nullopt;
    return "unknown built-in scene '" + std::string(nameOrPath) + "' (glTF import is not built into this binary)";
#else
    (void)out;
    (void)warnings;
    return "cannot load scene '" + std::string(nameOrPath) + "': no scene source is built into this binary yet";
#endif
}

Viewpoint defaultViewpoint(const Scene& scene, HierarchyKind kind, double aspect) {
    if (!scene.viewpoints.empty()) return scene.viewpoints.front();
    Viewpoint v;
    v.name = "fitted";
    const CullHierarchy& h = scene.hierarchy(kind).bvh;
    if (h.nodeCount() == 0 || h.aabb[0].empty() || !isFinite(h.aabb[0])) return v;
    const glm::dvec3 dir = glm::normalize(glm::dvec3(-1.0, -0.7, -1.0));  // looking down into the scene
    const FramedView f = frameBounds(glm::dvec3(h.aabb[0].min), glm::dvec3(h.aabb[0].max),
                                     glm::quatLookAtRH(dir, glm::dvec3(0, 1, 0)), v.fovY, aspect);
    v.pose = f.pose;
    v.nearDist = f.nearDist;
    v.farDist = f.farDist;
    return v;
}

uint64_t sceneGeometryHash(const Scene& scene) {
    const auto* v = reinterpret_cast<const unsigned char*>(scene.vertices.data());
    const auto* i = reinterpret_cast<const unsigned char*>(scene.indices.data());
    const uint64_t h = fnv1a({v, scene.vertices.size() * sizeof(Vertex)});
    return fnv1a({i, scene.indices.size() * sizeof(uint32_t)}, h);
}

}  // namespace vfc
