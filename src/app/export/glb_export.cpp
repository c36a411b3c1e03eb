#include "app/export/glb_export.h"

#include "app/common/json_writer.h"

#include <cstring>
#include <limits>
#include <map>
#include <tuple>

namespace vfc {
namespace {

static_assert(sizeof(Vertex) == 32, "the vertex buffer is exported as-is, interleaved with stride 32");

constexpr uint32_t kFloat = 5126, kUint = 5125;
constexpr uint32_t kArrayBuffer = 34962, kElementArrayBuffer = 34963;
constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();

struct Accessor {
    uint32_t view, byteOffset, componentType, count;
    const char* type;
    bool bounds;  // POSITION accessors must carry min and max
    glm::vec3 min{0.0f}, max{0.0f};
};

// Meshes and accessors for each distinct (geometry range, material) of the scene's draw items.
class MeshTable {
public:
    explicit MeshTable(const Scene& s) : s_(s) {}

    uint32_t meshFor(const DrawItem& d) {
        if (d.indexCount == 0) return kNone;
        const auto geoKey = std::make_tuple(d.firstIndex, d.indexCount, d.baseVertex);
        auto [g, newGeometry] = geometry_.try_emplace(geoKey, static_cast<uint32_t>(geometries_.size()));
        if (newGeometry) geometries_.push_back(addGeometry(d));
        const auto meshKey = std::make_pair(g->second, d.material < s_.materials.size() ? d.material : kNone);
        auto [m, newMesh] = mesh_.try_emplace(meshKey, static_cast<uint32_t>(meshes_.size()));
        if (newMesh) meshes_.push_back(meshKey);
        return m->second;
    }

    // glTF's top-level arrays must be absent or non-empty (glTF-Validator: EMPTY_ENTITY).
    [[nodiscard]] bool empty() const { return meshes_.empty(); }

    void writeMeshes(JsonWriter& w) const {
        if (meshes_.empty()) return;
        w.key("meshes").beginArray();
        for (const auto& [geo, material] : meshes_) {
            const uint32_t a = geometries_[geo];  // first of its four accessors
            w.newline().beginObject().key("primitives").beginArray().beginObject();
            w.key("attributes").beginObject().key("POSITION").value(a).key("NORMAL").value(a + 1);
            w.key("TEXCOORD_0").value(a + 2).endObject();
            w.key("indices").value(a + 3).key("mode").value(4);
            if (material != kNone) w.key("material").value(material);
            w.endObject().endArray().endObject();
        }
        w.endArray();
    }

    void writeAccessors(JsonWriter& w) const {
        if (accessors_.empty()) return;
        w.key("accessors").beginArray();
        for (const Accessor& a : accessors_) {
            w.newline().beginObject().key("bufferView").value(a.view).key("byteOffset").value(a.byteOffset);
            w.key("componentType").value(a.componentType).key("count").value(a.count).key("type").value(a.type);
            if (a.bounds) {
                w.key("min").floats(&a.min.x, 3);
                w.key("max").floats(&a.max.x, 3);
            }
            w.endObject();
        }
        w.endArray();
    }

    [[nodiscard]] const std::vector<uint32_t>& indices() const { return indices_; }

private:
    // glTF has no base vertex: each range's indices are rebased onto the smallest vertex it uses,
    // and its vertex accessors start there in the one interleaved vertex view (view 0).
    uint32_t addGeometry(const DrawItem& d) {
        uint32_t lo = kNone, hi = 0;
        for (uint32_t k = 0; k < d.indexCount; ++k) {
            const uint32_t v = s_.indices[d.firstIndex + k];
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        const uint32_t first = d.baseVertex + lo, count = hi - lo + 1;
        Accessor pos{0, first * 32u, kFloat, count, "VEC3", true};
        pos.min = pos.max = s_.vertices[first].position;
        for (uint32_t v = first; v < first + count; ++v) {
            pos.min = glm::min(pos.min, s_.vertices[v].position);
            pos.max = glm::max(pos.max, s_.vertices[v].position);
        }
        const auto a = static_cast<uint32_t>(accessors_.size());
        accessors_.push_back(pos);
        accessors_.push_back(Accessor{0, first * 32u + 12u, kFloat, count, "VEC3", false});
        accessors_.push_back(Accessor{0, first * 32u + 24u, kFloat, count, "VEC2", false});
        accessors_.push_back(Accessor{1, static_cast<uint32_t>(indices_.size() * 4), kUint, d.indexCount, "SCALAR", false});
        for (uint32_t k = 0; k < d.indexCount; ++k) indices_.push_back(s_.indices[d.firstIndex + k] - lo);
        return a;
    }

    const Scene& s_;
    std::map<std::tuple<uint32_t, uint32_t, uint32_t>, uint32_t> geometry_;
    std::vector<uint32_t> geometries_;  // geometry -> first accessor
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> mesh_;
    std::vector<std::pair<uint32_t, uint32_t>> meshes_;  // (geometry, material)
    std::vector<Accessor> accessors_;
    std::vector<uint32_t> indices_;
};

void meshNode(JsonWriter& w, MeshTable& meshes, const Scene& s, uint32_t item) {
    const DrawItem& d = s.drawItems[item];
    w.newline().beginObject();
    if (const uint32_t m = meshes.meshFor(d); m != kNone) w.key("mesh").value(m);
    const glm::mat4& t = s.transforms[d.transform];
    if (t != glm::mat4(1.0f)) w.key("matrix").floats(&t[0][0], 16);
    w.endObject();
}

// A node without children has no "children" at all: glTF forbids the empty array.
void childList(JsonWriter& w, uint32_t first, uint32_t count) {
    if (count == 0) return;
    w.key("children").beginArray();
    for (uint32_t k = 0; k < count; ++k) w.value(first + k);
    w.endArray();
}

void appendChunk(std::string& out, std::string_view data, uint32_t type, char pad) {
    const auto length = static_cast<uint32_t>((data.size() + 3) & ~size_t{3});
    out.append(reinterpret_cast<const char*>(&length), 4);
    out.append(reinterpret_cast<const char*>(&type), 4);
    out.append(data);
    out.append(length - data.size(), pad);
}

}  // namespace

std::string sceneToGlb(const Scene& s) {
    const SceneHierarchy& sh = s.authored;
    const CullHierarchy& h = sh.bvh;
    const uint32_t n = h.nodeCount();
    MeshTable meshes(s);
    JsonWriter w;
    w.beginObject();
    w.key("asset").beginObject().key("version").value("2.0").key("generator").value("vfcview export-gltf").endObject();
    w.key("scene").value(0).key("scenes").beginArray().beginObject().key("name").value(s.name);
    w.key("nodes").beginArray().value(0).endArray().endObject().endArray();

    // Nodes 0..n-1 mirror the hierarchy; a leaf standing for several draw items (or none, or a
    // scene without a hierarchy) gets one extra child node per item, numbered from n upwards.
    w.newline().key("nodes").beginArray();
    std::vector<uint32_t> extraItems;
    if (n == 0) {
        w.beginObject().key("name").value(s.name);
        childList(w, 1, static_cast<uint32_t>(s.drawItems.size()));
        w.endObject();
        for (uint32_t i = 0; i < s.drawItems.size(); ++i) extraItems.push_back(i);
    }
    for (uint32_t i = 0; i < n; ++i) {
        if (h.isLeaf(i)) {
            const uint32_t l = h.leafBegin[i];
            const uint32_t b = sh.leafDrawBegin[l], e = sh.leafDrawBegin[l + 1];
            if (e - b == 1) {
                meshNode(w, meshes, s, sh.leafDrawItems[b]);
                continue;
            }
            w.newline().beginObject();
            childList(w, n + static_cast<uint32_t>(extraItems.size()), e - b);
            w.endObject();
            for (uint32_t k = b; k < e; ++k) extraItems.push_back(sh.leafDrawItems[k]);
            continue;
        }
        w.newline().beginObject();
        if (i == 0) w.key("name").value(s.name);
        w.key("children").beginArray();
        for (uint32_t c = i + 1; c < h.subtreeEnd[i]; c = h.subtreeEnd[c]) w.value(c);
        w.endArray().endObject();
    }
    for (const uint32_t item : extraItems) meshNode(w, meshes, s, item);
    w.endArray();

    meshes.writeMeshes(w);
    if (!s.materials.empty()) {
        w.newline().key("materials").beginArray();
        for (const Material& m : s.materials) {
            w.newline().beginObject().key("name").value(m.name).key("pbrMetallicRoughness").beginObject();
            w.key("baseColorFactor").floats(&m.baseColor.x, 4).key("metallicFactor").value(0.0f);
            w.key("roughnessFactor").value(0.8f).endObject().endObject();
        }
        w.endArray();
    }
    meshes.writeAccessors(w);

    // A scene that draws nothing has no buffer: glTF forbids empty buffers and views.
    const size_t vertexBytes = meshes.empty() ? 0 : s.vertices.size() * sizeof(Vertex);
    const size_t indexBytes = meshes.indices().size() * 4;
    if (vertexBytes > 0) {
        w.newline().key("bufferViews").beginArray();
        w.beginObject().key("buffer").value(0).key("byteOffset").value(0).key("byteLength").value(uint64_t{vertexBytes});
        w.key("byteStride").value(32).key("target").value(kArrayBuffer).endObject();
        w.beginObject().key("buffer").value(0).key("byteOffset").value(uint64_t{vertexBytes});
        w.key("byteLength").value(uint64_t{indexBytes}).key("target").value(kElementArrayBuffer).endObject();
        w.endArray();
        w.key("buffers").beginArray().beginObject().key("byteLength").value(uint64_t{vertexBytes + indexBytes});
        w.endObject().endArray();
    }
    w.endObject();

    std::string bin(vertexBytes + indexBytes, '\0');
    if (vertexBytes) std::memcpy(bin.data(), s.vertices.data(), vertexBytes);
    if (indexBytes) std::memcpy(bin.data() + vertexBytes, meshes.indices().data(), indexBytes);

    std::string out(12, '\0');
    appendChunk(out, w.text(), 0x4E4F534Au, ' ');  // "JSON", padded with spaces as the spec asks
    if (!bin.empty()) appendChunk(out, bin, 0x004E4942u, '\0');  // "BIN"
    const uint32_t header[3] = {0x46546C67u, 2u, static_cast<uint32_t>(out.size())};  // "glTF", version 2
    std::memcpy(out.data(), header, sizeof header);
    return out;
}

}  // namespace vfc
