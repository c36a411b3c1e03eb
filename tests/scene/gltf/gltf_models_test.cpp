// Every model in ../shared/models loads with the node and triangle counts of its README, with
// consistent hierarchies; Duck-Draco is refused naming its extension.

#include "gltf_test_support.h"

#include "scene/gltf/bvh_builder.h"
#include "scene/gltf/gltf_importer.h"
#include "scene/loader/scene_loader.h"

#include <algorithm>
#include <vector>

namespace vfc {
namespace {

struct ModelCase {
    const char* file;  // under models/
    uint32_t nodes, primitives;
    uint64_t uniqueTriangles, instancedTriangles;
    size_t viewpoints;
    uint32_t authoredNodes, authoredLeaves;
    uint16_t authoredDepth;
};

// From ../shared/models/README.md (nodes, primitives, triangles unique / instanced), then the
// authored hierarchy (nodes, leaves, depth) counted from each file's node tree by the rule in
// gltf_importer.h: a childless node with one primitive is a leaf, any other node a group plus
// one leaf per primitive of its own mesh, a synthetic root only above several root nodes.
// E.g. Box: root node -> mesh node (one primitive) = 2 nodes, depth 1; Duck: root -> {camera
// node (empty leaf), mesh node} = 3; dream-apartment: one node with 67 primitives = 68, depth 1;
// BoxAnimated and 2CylinderEngine list two root nodes (BoxAnimated: synthetic root -> {mesh
// node, node -> node -> mesh node} = 5, depth 3).
const ModelCase kModels[] = {
    {"2CylinderEngine/2CylinderEngine.gltf", 82, 34, 75730, 121496, 1, 159, 116, 7},
    {"VC/VC.gltf", 234, 167, 8383, 8383, 14, 296, 181, 4},
    {"dream-apartment/dream-apartment.gltf", 1, 67, 177934, 177934, 0, 68, 67, 1},
    {"BoxAnimated/BoxAnimated.gltf", 4, 2, 254, 254, 0, 5, 2, 3},
    {"SimpleSparseAccessor/SimpleSparseAccessor.gltf", 1, 1, 12, 12, 0, 1, 1, 0},
    {"Duck/Duck.gltf", 3, 1, 4212, 4212, 1, 3, 2, 1},
    {"Box/Box.gltf", 2, 1, 12, 12, 0, 2, 1, 1},
};

class SharedModel : public testing::TestWithParam<ModelCase> {};

TEST_P(SharedModel, LoadsWithReadmeCountsAndConsistentHierarchies) {
    const ModelCase& c = GetParam();
    VFC_REQUIRE_SHARED(std::string("models/") + c.file);
    Scene scene;
    std::vector<std::string> warnings;
    GltfImportStats stats;
    const auto err = importGltf(test::sharedDir() / "models" / c.file, scene, warnings, &stats);
    ASSERT_FALSE(err.has_value()) << *err;
    EXPECT_EQ(stats.nodes, c.nodes);
    EXPECT_EQ(stats.primitives, c.primitives);
    EXPECT_EQ(stats.skippedPrimitives, 0u);
    EXPECT_EQ(stats.uniqueTriangles, c.uniqueTriangles);
    EXPECT_EQ(scene.triangleCount, c.instancedTriangles);
    EXPECT_EQ(scene.viewpoints.size(), c.viewpoints);
    test::expectConsistentScene(scene);
    EXPECT_EQ(scene.authored.bvh.nodeCount(), c.authoredNodes);
    EXPECT_EQ(scene.authored.bvh.leafCount(), c.authoredLeaves);
    EXPECT_EQ(scene.authored.bvh.maxDepth, c.authoredDepth);
    // Rebuilt: every chunk drawn by exactly one leaf, at most kMaxLeafItems (small ones) per leaf.
    const SceneHierarchy& r = scene.rebuilt;
    EXPECT_LE(r.bvh.leafCount(), scene.drawItems.size());
    EXPECT_GE(r.bvh.leafCount() * kMaxLeafItems, scene.drawItems.size());
    std::vector<uint32_t> drawn(r.leafDrawItems.begin(), r.leafDrawItems.end());
    std::sort(drawn.begin(), drawn.end());
    ASSERT_EQ(drawn.size(), scene.drawItems.size());
    for (uint32_t i = 0; i < drawn.size(); ++i) ASSERT_EQ(drawn[i], i) << "draw item " << i;
    for (const auto& w : warnings) ADD_FAILURE() << "unexpected warning: " << w;
}

INSTANTIATE_TEST_SUITE_P(Models, SharedModel, testing::ValuesIn(kModels), [](const auto& info) {
    std::string name = info.param.file;
    name = name.substr(0, name.find('/'));
    for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return name;
});

TEST(SharedModels, DreamApartmentGetsAMultiLevelRebuiltHierarchy) {
    VFC_REQUIRE_SHARED("models/dream-apartment/dream-apartment.gltf");
    Scene scene;
    std::vector<std::string> warnings;
    ASSERT_FALSE(importGltf(test::sharedDir() / "models/dream-apartment/dream-apartment.gltf", scene, warnings));
    // One node holding 67 primitives: the authored tree is that node -> 67 leaves.
    EXPECT_EQ(scene.authored.bvh.maxDepth, 1);
    EXPECT_EQ(scene.authored.bvh.leafCount(), 67u);
    const CullHierarchy& r = scene.rebuilt.bvh;
    EXPECT_GT(r.leafCount(), 67u) << "large primitives must be split into chunks";
    EXPECT_GE(r.maxDepth, 5);
    for (uint32_t l = 0; l < r.leafCount(); ++l) EXPECT_LE(r.leafTriangles[l], 2048u);
}

TEST(SharedModels, DuckTextureIsDecoded) {
    VFC_REQUIRE_SHARED("models/Duck/Duck.gltf");
    Scene scene;
    std::vector<std::string> warnings;
    ASSERT_FALSE(importGltf(test::sharedDir() / "models/Duck/Duck.gltf", scene, warnings));
    ASSERT_EQ(scene.textures.size(), 1u);
    EXPECT_GT(scene.textures[0].width, 0u);
    ASSERT_GE(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].texture, 0);
}

TEST(SharedModels, DracoIsRefusedNamingTheExtension) {
    VFC_REQUIRE_SHARED("models/Duck-Draco/Duck.gltf");
    const std::string file = (test::sharedDir() / "models/Duck-Draco/Duck.gltf").string();
    Scene scene;
    std::vector<std::string> warnings;
    const auto err = loadScene(file, {}, scene, warnings);
    ASSERT_TRUE(err.has_value());
    EXPECT_EQ(err->rfind(file + ": ", 0), 0u) << *err;
    EXPECT_NE(err->find("KHR_draco_mesh_compression"), std::string::npos) << *err;
    EXPECT_EQ(err->find('\n'), std::string::npos) << "one line";
}

}  // namespace
}  // namespace vfc
