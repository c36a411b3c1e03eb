#include "test_scene.h"

#include "vfc/scene/hierarchy_builder.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <string>
#include <utility>

namespace vfc::test {
namespace {

// A unit cube centred at the origin, 24 vertices (flat normals).
void appendCube(Scene& s) {
    const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const glm::vec3& n : normals) {
        const glm::vec3 u = glm::abs(n.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        const glm::vec3 v = glm::cross(n, u);
        const auto base = static_cast<uint32_t>(s.vertices.size());
        const glm::vec2 uvs[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        const float sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
        for (int k = 0; k < 4; ++k) s.vertices.push_back({0.5f * (n + sx[k] * u + sy[k] * v), n, uvs[k]});
        for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) s.indices.push_back(base + i);
    }
}

// The corners of that cube placed by `m`.
std::vector<glm::vec3> cubeCorners(const glm::mat4& m) {
    std::vector<glm::vec3> points;
    for (int k = 0; k < 8; ++k)
        points.push_back(
            glm::vec3(m * glm::vec4((k & 1) ? 0.5f : -0.5f, (k & 2) ? 0.5f : -0.5f, (k & 4) ? 0.5f : -0.5f, 1.0f)));
    return points;
}

// One more leaf under `parent`: the shared unit cube (appendCube) placed by `m`, with `material`.
void addCubeLeaf(Scene& s, HierarchyBuilder& b, int32_t parent, const glm::mat4& m, uint32_t material = 0) {
    s.transforms.push_back(m);
    const auto item = static_cast<uint32_t>(s.drawItems.size());
    s.drawItems.push_back({0, 36, 0, material, static_cast<uint32_t>(s.transforms.size() - 1)});
    b.addLeaf(parent, cubeCorners(m), 12, item);
}

// The authored hierarchy from `b`, each leaf drawing the one draw item its payload names.
void setAuthoredHierarchy(Scene& s, HierarchyBuilder& b) {
    s.authored.bvh = b.build();
    const CullHierarchy& h = s.authored.bvh;
    for (uint32_t leaf = 0; leaf < h.leafCount(); ++leaf) {
        s.authored.leafDrawBegin.push_back(leaf);
        s.authored.leafDrawItems.push_back(h.nodePayload[h.leafNode[leaf]]);
    }
    s.authored.leafDrawBegin.push_back(h.leafCount());
}

// Viewpoint 0 of the occluded-boxes scenes: at z = 5, looking down -z.
Viewpoint frontViewpoint() {
    Viewpoint vp;
    vp.name = "front";
    vp.pose.position = {0.0, 0.0, 5.0};  // identity orientation: looking down -z
    vp.fovY = 0.8;
    vp.nearDist = 0.1;
    vp.farDist = 100.0;
    return vp;
}

// The occluded-boxes scenes before their leaves: the unit cube, one material, viewpoint 0.
Scene boxesSeenFromTheFront(const std::string& name) {
    Scene s;
    s.name = name;
    s.source = "test:" + name;
    appendCube(s);
    s.materials.push_back({"box", glm::vec4(0.8f, 0.5f, 0.3f, 1.0f), -1});
    s.viewpoints.push_back(frontViewpoint());
    return s;
}

}  // namespace

Scene makeCubeGridScene(int columns, int rows) {
    Scene s;
    s.name = "cube-grid";
    s.source = "test:cube-grid";
    appendCube(s);
    // A 2x2 checker texture for the floor, so textures are exercised too.
    s.textures.push_back({"checker", 2, 2, {230, 230, 230, 255, 60, 60, 60, 255, 60, 60, 60, 255, 230, 230, 230, 255}});
    s.materials.push_back({"floor", glm::vec4(1.0f), 0});

    HierarchyBuilder b;
    const int32_t root = b.addGroup(HierarchyBuilder::kNoParent);
    auto addItem = [&](const glm::mat4& m, uint32_t material, int32_t parent) {
        const auto item = static_cast<uint32_t>(s.drawItems.size());
        s.transforms.push_back(m);
        s.drawItems.push_back({0, 36, 0, material, static_cast<uint32_t>(s.transforms.size() - 1)});
        b.addLeaf(parent, cubeCorners(m), 12, item);
    };
    addItem(glm::scale(glm::translate(glm::mat4(1.0f), {0, -0.55f, 0}), {columns * 2.0f + 2, 0.1f, rows * 2.0f + 2}), 0,
            root);
    for (int r = 0; r < rows; ++r) {
        const int32_t row = b.addGroup(root);
        for (int c = 0; c < columns; ++c) {
            const auto material = static_cast<uint32_t>(s.materials.size());
            const float hue = static_cast<float>(r * columns + c) / static_cast<float>(rows * columns);
            s.materials.push_back({"cube", glm::vec4(0.3f + 0.7f * hue, 0.8f - 0.5f * hue, 0.4f + 0.3f * (c % 2), 1.0f), -1});
            const glm::vec3 at(2.0f * c - columns + 1.0f, 0.0f, 2.0f * r - rows + 1.0f);
            const glm::mat4 m = glm::rotate(glm::translate(glm::mat4(1.0f), at), 0.3f * c, glm::vec3(0, 1, 0));
            addItem(glm::scale(m, glm::vec3(1.0f, 1.0f + 0.25f * r, 1.0f)), material, row);
        }
    }
    setAuthoredHierarchy(s, b);
    s.triangleCount = 12ull * s.drawItems.size();

    Viewpoint vp;
    vp.name = "front";
    vp.pose.position = {0.0, 4.0, rows + 6.0};
    vp.pose.orientation = glm::quatLookAtRH(glm::normalize(glm::dvec3(0.0, -4.0, -(rows + 6.0))), glm::dvec3(0, 1, 0));
    vp.fovY = 0.9;
    vp.nearDist = 0.1;
    vp.farDist = 100.0;
    s.viewpoints.push_back(vp);
    return s;
}

Scene makeOffCentrePartScene(float scale) {
    Scene s;
    s.name = "off-centre-part";
    s.source = "test:off-centre-part";
    appendCube(s);
    s.materials.push_back({"steel", glm::vec4(0.8f, 0.3f, 0.2f, 1.0f), -1});
    const float toUnits = scale / 0.01f;
    glm::mat4 node = glm::translate(glm::mat4(1.0f), glm::vec3(7000, -2500, 4000) * toUnits);
    node = glm::rotate(node, -glm::half_pi<float>(), glm::vec3(1, 0, 0));
    node = glm::scale(node, glm::vec3(scale));
    HierarchyBuilder b;
    const int32_t root = b.addGroup(HierarchyBuilder::kNoParent);
    // In millimetres, the part's own frame: the bar along x, the block at its +x end.
    for (const auto& [at, size] : {std::pair{glm::vec3(2000, 0, 0), glm::vec3(4000, 200, 200)},
                                   std::pair{glm::vec3(3800, 0, 150), glm::vec3(400, 600, 400)}}) {
        const glm::mat4 m = glm::scale(glm::translate(node, at), size);
        addCubeLeaf(s, b, root, m);
    }
    setAuthoredHierarchy(s, b);
    s.triangleCount = 24;
    return s;
}

Scene makeOccludedBoxesScene(float hiddenCentreZ) {
    Scene s = boxesSeenFromTheFront("occluded-boxes");
    HierarchyBuilder b;
    const int32_t root = b.addGroup(HierarchyBuilder::kNoParent);
    // In draw-item order: hidden, front, off-screen (OccludedBoxes).
    for (const auto& [at, size] : {std::pair{glm::vec3(0, 0, hiddenCentreZ), 1.0f}, std::pair{glm::vec3(0, 0, 0), 2.0f},
                                   std::pair{glm::vec3(30, 0, 0), 1.0f}}) {
        const glm::mat4 m = glm::scale(glm::translate(glm::mat4(1.0f), at), glm::vec3(size));
        addCubeLeaf(s, b, root, m);
    }
    setAuthoredHierarchy(s, b);
    s.triangleCount = 36;
    return s;
}

Scene makeWallAndHiddenGroupScene(float faceZ, int count) {
    Scene s = boxesSeenFromTheFront("wall-and-hidden-group");
    HierarchyBuilder b;
    const int32_t root = b.addGroup(HierarchyBuilder::kNoParent);
    addCubeLeaf(s, b, root, glm::scale(glm::mat4(1.0f), glm::vec3(2.0f)));
    const int32_t group = b.addGroup(root);
    constexpr float kSize = 0.2f;
    for (int k = 0; k < count; ++k) {
        const float x = (static_cast<float>(k) - 0.5f * static_cast<float>(count - 1)) * kSize;
        const glm::vec3 at(x, 0.0f, faceZ - 0.5f * kSize);
        addCubeLeaf(s, b, group, glm::scale(glm::translate(glm::mat4(1.0f), at), glm::vec3(kSize)));
    }
    setAuthoredHierarchy(s, b);
    s.triangleCount = 12 * (1 + count);
    return s;
}

Scene makeFarOutWallScene(float x0, int boxesPerGroup) {
    Scene s;
    s.name = "far-out-wall";
    s.source = "test:far-out-wall";
    appendCube(s);
    s.materials.push_back({"wall", glm::vec4(0.5f, 0.5f, 0.5f, 1.0f), -1});
    s.materials.push_back({"box", glm::vec4(1.0f, 0.0f, 0.0f, 1.0f), -1});
    const float wallX = x0 + kFarOutWallDistance;
    HierarchyBuilder b;
    const int32_t root = b.addGroup(HierarchyBuilder::kNoParent);
    const auto placed = [](glm::vec3 min, glm::vec3 size) {
        return glm::scale(glm::translate(glm::mat4(1.0f), min + 0.5f * size), size);
    };
    addCubeLeaf(s, b, root, placed({wallX, -150.0f, -150.0f}, {0.01f, 300.0f, 300.0f}), 0);
    int32_t group = root;
    for (int k = 0; k < kFarOutWallBoxes; ++k) {
        if (k % boxesPerGroup == 0) group = boxesPerGroup > 1 ? b.addGroup(root) : root;
        // Rows of 11 boxes 3 m apart, each box a centimetre further behind than the last.
        const float gap = 0.05f + 0.01f * static_cast<float>(k);
        const float y = 3.0f * static_cast<float>(k % 11 - 5), z = 3.0f * static_cast<float>(k / 11 - 3);
        addCubeLeaf(s, b, group, placed({wallX + 0.01f + gap, y - 1.2f, z - 1.2f}, {1.0f, 2.4f, 2.4f}), 1);
    }
    setAuthoredHierarchy(s, b);
    s.triangleCount = 12ull * s.drawItems.size();
    Viewpoint vp;
    vp.name = "facing the wall";
    vp.pose.position = {x0, 0.0, 0.0};
    vp.pose.orientation = glm::angleAxis(-glm::half_pi<double>(), glm::dvec3(0, 1, 0));  // -z turned to +x
    vp.fovY = 1.0;
    vp.nearDist = 0.1;
    vp.farDist = 2000.0;
    s.viewpoints.push_back(vp);
    return s;
}

}  // namespace vfc::test
