#include "app/common/scene_memory.h"

namespace vfc {
namespace {

template <class T>
uint64_t bytes(const std::vector<T>& v) {
    return v.size() * sizeof(T);
}

uint64_t hierarchyBytes(const SceneHierarchy& s) {
    const CullHierarchy& h = s.bvh;
    return bytes(h.subtreeEnd) + bytes(h.parent) + bytes(h.depth) + bytes(h.aabb) + bytes(h.obb) + bytes(h.sphere) +
           bytes(h.leafBegin) + bytes(h.leafEnd) + bytes(h.leafNode) + bytes(h.leafTriangles) +
           bytes(h.leafTrianglePrefix) + bytes(h.nodePayload) + bytes(s.leafDrawBegin) + bytes(s.leafDrawItems);
}

}  // namespace

SceneMemory sceneMemory(const Scene& scene) {
    SceneMemory m;
    m.geometryBytes = bytes(scene.vertices) + bytes(scene.indices) + bytes(scene.drawItems) + bytes(scene.transforms) +
                      bytes(scene.materials);
    for (const Texture& t : scene.textures) m.geometryBytes += bytes(t.rgba);
    m.hierarchyBytes = hierarchyBytes(scene.authored) + hierarchyBytes(scene.rebuilt);
    return m;
}

}  // namespace vfc
