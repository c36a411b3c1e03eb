#pragma once
// A renderable scene: shared geometry buffers, materials, draw items, and the culling
// hierarchies over the draw items. Produced by the built-in generators and the glTF importer,
// consumed by the renderer (which never sees a culler) and by the cullers (which never see
// geometry).

#include "vfc/math/camera_pose.h"
#include "vfc/scene/cull_hierarchy.h"
#include "vfc/scene/scene_animation.h"

#include <cstdint>
#include <string>
#include <vector>

namespace vfc {

struct Vertex {
    glm::vec3 position{0.0f};  // in the draw item's local space
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec2 uv{0.0f};
};

struct Texture {
    std::string name;
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;  // width * height * 4 bytes
};

struct Material {
    std::string name;
    glm::vec4 baseColor{1.0f};
    int32_t texture = -1;  // index into Scene::textures, -1 for none
};

// One indexed triangle list drawn with one transform and one material: a range of
// Scene::indices, relative to `baseVertex` in Scene::vertices.
struct DrawItem {
    uint32_t firstIndex = 0;
    uint32_t indexCount = 0;
    uint32_t baseVertex = 0;
    uint32_t material = 0;
    uint32_t transform = 0;  // index into Scene::transforms (local -> world)
};

// A culling hierarchy plus which draw items each of its leaves stands for: leaf ordinal l draws
// leafDrawItems[leafDrawBegin[l] .. leafDrawBegin[l + 1]).
struct SceneHierarchy {
    CullHierarchy bvh;
    std::vector<uint32_t> leafDrawBegin;  // leafCount + 1 entries
    std::vector<uint32_t> leafDrawItems;
};

// A named camera (glTF cameras, or a generator's suggested start).
struct Viewpoint {
    std::string name;
    CameraPose pose;
    double fovY = 0.8;  // radians
    double nearDist = 0.1, farDist = 1000.0;
};

enum class HierarchyKind : uint8_t { Authored, Rebuilt };

struct Scene {
    std::string name;    // built-in name or file name
    std::string source;  // "builtin:factory" or the file path
    // The other files the scene was read from (a .gltf's external buffers and images), which no
    // result may replace.
    std::vector<std::string> sideFiles;
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;
    std::vector<glm::mat4> transforms;
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<DrawItem> drawItems;
    // The hierarchy as the source authored it (the generator's hall -> zones -> lines -> machines
    // -> parts, or the glTF node tree) and one rebuilt over the geometry (a BVH). Built-in scenes
    // may leave `rebuilt` empty when their authored tree is already a good BVH.
    SceneHierarchy authored;
    SceneHierarchy rebuilt;
    std::vector<Viewpoint> viewpoints;
    uint64_t triangleCount = 0;  // over all draw items
    // What moves under --animate (empty for a static scene). The transforms and the hierarchies
    // above hold the scene at rest; an animated run poses and refits copies of them.
    SceneAnimation animation;

    [[nodiscard]] bool hasRebuilt() const { return rebuilt.bvh.nodeCount() > 0; }
    // Rebuilt is the authored tree where the scene has no rebuilt one: what the bench's sweep
    // over several scenes wants. A request for the rebuilt tree of one scene is checked first
    // (vfcview refuses it by name rather than cull another tree than the one asked for).
    [[nodiscard]] const SceneHierarchy& hierarchy(HierarchyKind k) const {
        return (k == HierarchyKind::Rebuilt && hasRebuilt()) ? rebuilt : authored;
    }
};

}  // namespace vfc
