#include "scene/builtin/scene_assembler.h"

#include <glm/gtc/quaternion.hpp>

#include <limits>

namespace vfc {
namespace {

// Payload of groups: they draw nothing.
constexpr uint32_t kNoDrawItem = std::numeric_limits<uint32_t>::max();

}  // namespace

SceneAssembler::SceneAssembler() { builder_.addGroup(HierarchyBuilder::kNoParent, kNoDrawItem); }

uint32_t SceneAssembler::material(std::string_view name, const glm::vec4& baseColor) {
    scene_.materials.push_back(Material{std::string(name), baseColor, -1});
    return static_cast<uint32_t>(scene_.materials.size() - 1);
}

SceneAssembler::MeshId SceneAssembler::mesh(const std::string& key, const std::function<void(MeshBuilder&)>& build) {
    if (auto it = meshByKey_.find(key); it != meshByKey_.end()) return it->second;
    MeshBuilder b;
    build(b);
    MeshData data = b.take();
    const MeshRange r{static_cast<uint32_t>(scene_.indices.size()), static_cast<uint32_t>(data.indices.size()),
                      static_cast<uint32_t>(scene_.vertices.size()), static_cast<uint32_t>(data.vertices.size())};
    scene_.vertices.insert(scene_.vertices.end(), data.vertices.begin(), data.vertices.end());
    scene_.indices.insert(scene_.indices.end(), data.indices.begin(), data.indices.end());
    meshes_.push_back(r);
    const auto id = static_cast<MeshId>(meshes_.size() - 1);
    meshByKey_.emplace(key, id);
    return id;
}

uint32_t SceneAssembler::transform(const glm::mat4& localToWorld) {
    scene_.transforms.push_back(localToWorld);
    return static_cast<uint32_t>(scene_.transforms.size() - 1);
}

int32_t SceneAssembler::group(int32_t parent) { return builder_.addGroup(parent, kNoDrawItem); }

void SceneAssembler::part(int32_t parent, MeshId meshId, uint32_t materialIndex, uint32_t transformIndex) {
    const MeshRange& r = meshes_[meshId];
    const glm::mat4& m = scene_.transforms[transformIndex];
    scratch_.resize(r.vertexCount);
    for (uint32_t i = 0; i < r.vertexCount; ++i)
        scratch_[i] = glm::vec3(m * glm::vec4(scene_.vertices[r.baseVertex + i].position, 1.0f));
    const auto item = static_cast<uint32_t>(scene_.drawItems.size());
    scene_.drawItems.push_back(DrawItem{r.firstIndex, r.indexCount, r.baseVertex, materialIndex, transformIndex});
    builder_.addLeaf(parent, scratch_, r.indexCount / 3, item);
}

int32_t SceneAssembler::joint(const Joint& j) {
    scene_.animation.joints.push_back(j);
    return static_cast<int32_t>(scene_.animation.joints.size() - 1);
}

void SceneAssembler::viewpoint(std::string name, const glm::vec3& eye, const glm::vec3& target, double farDist) {
    Viewpoint v;
    v.name = std::move(name);
    v.pose.position = glm::dvec3(eye);
    v.pose.orientation = glm::quatLookAtRH(glm::normalize(glm::dvec3(target) - glm::dvec3(eye)), glm::dvec3(0, 1, 0));
    v.farDist = farDist;
    scene_.viewpoints.push_back(std::move(v));
}

void SceneAssembler::finish(std::string_view name, Scene& out) {
    scene_.name = std::string(name);
    scene_.source = "builtin:" + std::string(name);
    SceneHierarchy& h = scene_.authored;
    h.bvh = builder_.build();
    // Leaf ordinals are depth-first; the payload maps each leaf back to its part's draw item.
    h.leafDrawBegin.assign(1, 0);
    h.leafDrawItems.clear();
    for (uint32_t l = 0; l < h.bvh.leafCount(); ++l) {
        const uint32_t item = h.bvh.nodePayload[h.bvh.leafNode[l]];
        if (item != kNoDrawItem) h.leafDrawItems.push_back(item);
        h.leafDrawBegin.push_back(static_cast<uint32_t>(h.leafDrawItems.size()));
    }
    scene_.triangleCount = 0;
    for (const DrawItem& d : scene_.drawItems) scene_.triangleCount += d.indexCount / 3;
    out = std::move(scene_);
    scene_ = Scene{};
}

}  // namespace vfc
