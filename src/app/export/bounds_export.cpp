#include "app/export/bounds_export.h"

#include "app/common/json_writer.h"

namespace vfc {
namespace {

void vec3(JsonWriter& w, const glm::vec3& v) { w.floats(&v.x, 3); }

void node(JsonWriter& w, const CullHierarchy& h, uint32_t i) {
    const bool leaf = h.isLeaf(i);
    w.newline().beginObject();
    w.key("id").value(i).key("parent").value(h.parent[i]).key("depth").value(h.depth[i]);
    w.key("leaf").value(leaf).key("triangles").value(h.trianglesInLeafRange(h.leafBegin[i], h.leafEnd[i]));
    const Aabb& a = h.aabb[i];
    w.key("aabb").beginObject().key("min");
    vec3(w, a.min);
    w.key("max");
    vec3(w, a.max);
    w.endObject();
    const Sphere& s = h.sphere[i];
    w.key("sphere").beginObject().key("center");
    vec3(w, s.center);
    w.key("radius").value(s.radius).endObject();
    const Obb& o = h.obb[i];
    w.key("obb").beginObject().key("center");
    vec3(w, o.center);
    w.key("axes").beginArray();
    for (int k = 0; k < 3; ++k) vec3(w, o.axes[k]);
    w.endArray().key("half");
    vec3(w, o.half);
    w.endObject();
    w.endObject();
}

}  // namespace

std::string boundsJson(const Scene& scene, HierarchyKind kind) {
    const SceneHierarchy& sh = scene.hierarchy(kind);
    const CullHierarchy& h = sh.bvh;
    const bool rebuilt = &sh == &scene.rebuilt;
    JsonWriter w;
    w.beginObject();
    w.key("format").value("vfcview-bounds").key("version").value(1);
    w.key("scene").value(scene.name).key("source").value(scene.source);
    w.key("hierarchy").value(rebuilt ? "rebuilt" : "authored");
    w.newline().key("totals").beginObject();
    w.key("nodes").value(h.nodeCount()).key("leaves").value(h.leafCount());
    w.key("triangles").value(h.leafCount() > 0 ? h.leafTrianglePrefix.back() : uint64_t{0});
    w.key("sceneTriangles").value(scene.triangleCount);
    w.key("depth").value(h.maxDepth).endObject();
    w.newline().key("nodes").beginArray();
    for (uint32_t i = 0; i < h.nodeCount(); ++i) node(w, h, i);
    w.newline().endArray().endObject();
    return w.take() + "\n";
}

}  // namespace vfc
