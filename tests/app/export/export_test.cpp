#include "app/export/bounds_export.h"
#include "app/export/export_command.h"
#include "app/export/glb_export.h"
#include "scene/builtin_scenes.h"
#include "vfc/scene/hierarchy_builder.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <filesystem>
#include <fstream>
#include <cstring>

namespace vfc {
namespace {
namespace fs = std::filesystem;

fs::path tempDir() {
    const fs::path d = fs::temp_directory_path() / ("vfc_app_export_tests_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                                    "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(d);
    return d;
}

int run(int (*cmd)(std::span<const std::string_view>), std::vector<std::string_view> args) {
    return cmd(std::span<const std::string_view>(args));
}

glm::vec3 vec3(const nlohmann::json& j) { return {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()}; }

TEST(ExportBounds, JsonRoundTripsCountsAndVolumesExactly) {
    const fs::path dir = tempDir();
    const std::string file = (dir / "cell.json").string();
    ASSERT_EQ(run(runExportBounds, {"cell", "-o", file}), 0);
    std::ifstream in(file);
    const nlohmann::json j = nlohmann::json::parse(in);
    Scene s;
    ASSERT_TRUE(makeBuiltinScene("cell", 1, s));
    const CullHierarchy& h = s.authored.bvh;
    EXPECT_EQ(j["format"], "vfcview-bounds");
    EXPECT_EQ(j["scene"], "cell");
    EXPECT_EQ(j["totals"]["nodes"], h.nodeCount());
    EXPECT_EQ(j["totals"]["leaves"], h.leafCount());
    EXPECT_EQ(j["totals"]["triangles"], s.triangleCount);
    EXPECT_EQ(j["totals"]["depth"], h.maxDepth);
    ASSERT_EQ(j["nodes"].size(), h.nodeCount());
    uint64_t leafTriangles = 0;
    for (uint32_t i = 0; i < h.nodeCount(); ++i) {
        const auto& n = j["nodes"][i];
        ASSERT_EQ(n["id"], i);
        ASSERT_EQ(n["parent"], h.parent[i]);
        ASSERT_EQ(n["leaf"], h.isLeaf(i));
        if (h.isLeaf(i)) leafTriangles += n["triangles"].get<uint64_t>();
        // Shortest round-trip float text: the bounds come back bit for bit.
        ASSERT_EQ(vec3(n["aabb"]["min"]), h.aabb[i].min) << i;
        ASSERT_EQ(vec3(n["aabb"]["max"]), h.aabb[i].max) << i;
        ASSERT_EQ(vec3(n["sphere"]["center"]), h.sphere[i].center) << i;
        ASSERT_EQ(n["sphere"]["radius"].get<float>(), h.sphere[i].radius) << i;
        ASSERT_EQ(vec3(n["obb"]["center"]), h.obb[i].center) << i;
        ASSERT_EQ(vec3(n["obb"]["half"]), h.obb[i].half) << i;
        for (int k = 0; k < 3; ++k) ASSERT_EQ(vec3(n["obb"]["axes"][k]), h.obb[i].axes[k]) << i;
    }
    EXPECT_EQ(leafTriangles, s.triangleCount);
    EXPECT_EQ(j["nodes"][0]["triangles"], s.triangleCount) << "an inner node counts its subtree";
    EXPECT_EQ(j["nodes"][0]["parent"], -1);
}

TEST(ExportBounds, NonFiniteVolumesBecomeNull) {
    Scene s;
    s.name = "nan";
    HierarchyBuilder b;
    const int32_t root = b.addGroup(HierarchyBuilder::kNoParent);
    const glm::vec3 pts[] = {{0, 0, 0}, {NAN, 1, 1}};
    b.addLeaf(root, pts, 1);
    s.authored.bvh = b.build();
    const nlohmann::json j = nlohmann::json::parse(boundsJson(s, HierarchyKind::Authored));
    EXPECT_TRUE(j["nodes"][1]["aabb"]["min"][0].is_null());
    EXPECT_TRUE(j["nodes"][0]["sphere"]["radius"].is_null()) << "the poisoned child poisons its parent";
}

TEST(ExportCommands, BadInputExitsTwoAndLeavesNoFile) {
    const fs::path dir = tempDir();
    const std::string file = (dir / "out.json").string();
    EXPECT_EQ(run(runExportBounds, {"no-such-scene", "-o", file}), 2);
    EXPECT_EQ(run(runExportBounds, {"cell"}), 2) << "missing -o";
    EXPECT_EQ(run(runExportBounds, {"cell", "-o"}), 2);
    EXPECT_EQ(run(runExportGltf, {"cell", "-o", file, "--bogus"}), 2);
    EXPECT_EQ(run(runExportBounds, {"cell", "-o", file, "--seed", "x1"}), 2);
    EXPECT_FALSE(fs::exists(file));
    EXPECT_TRUE(fs::is_empty(dir));
    // A folder that cannot be made (a file is in its way): refused before the scene is loaded,
    // nothing left behind.
    const fs::path blocker = dir / "a-file";
    std::ofstream(blocker) << "x";
    EXPECT_EQ(run(runExportGltf, {"cell", "-o", (blocker / "out.glb").string()}), 2);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1) << "no temporary left behind";
    // A missing folder is made, as a capture makes its own.
    EXPECT_EQ(run(runExportGltf, {"cell", "-o", (dir / "new-folder" / "out.glb").string()}), 0);
    EXPECT_TRUE(fs::exists(dir / "new-folder" / "out.glb"));
    EXPECT_EQ(run(runExportGltf, {"--help"}), 0);
}

// Triangles drawn by the glTF scene: every mesh instance's primitives, walking the node tree.
uint64_t gltfTriangles(const tinygltf::Model& m, int node) {
    const tinygltf::Node& n = m.nodes.at(node);
    uint64_t t = 0;
    if (n.mesh >= 0)
        for (const auto& p : m.meshes.at(n.mesh).primitives) t += m.accessors.at(p.indices).count / 3;
    for (int c : n.children) t += gltfTriangles(m, c);
    return t;
}

TEST(ExportGltf, TinyGltfLoadsTheGlbWithTheSameTrianglesAndTree) {
    const fs::path dir = tempDir();
    for (const char* name : {"cell", "shopfloor"}) {
        const std::string file = (dir / (std::string(name) + ".glb")).string();
        ASSERT_EQ(run(runExportGltf, {name, "-o", file}), 0);
        tinygltf::TinyGLTF loader;
        tinygltf::Model model;
        std::string err, warn;
        ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, file)) << err;
        EXPECT_TRUE(warn.empty()) << warn;
        Scene s;
        ASSERT_TRUE(makeBuiltinScene(name, 1, s));
        ASSERT_EQ(model.scenes.size(), 1u);
        ASSERT_EQ(model.scenes[0].nodes.size(), 1u);
        EXPECT_EQ(gltfTriangles(model, model.scenes[0].nodes[0]), s.triangleCount) << name;
        EXPECT_EQ(model.nodes.size(), s.authored.bvh.nodeCount()) << "one glTF node per hierarchy node";
        EXPECT_EQ(model.materials.size(), s.materials.size());
        EXPECT_FLOAT_EQ(static_cast<float>(model.materials[3].pbrMetallicRoughness.baseColorFactor[1]),
                        s.materials[3].baseColor.g);
        // Shared part geometry is written once: fewer meshes than parts.
        EXPECT_LT(model.meshes.size(), s.drawItems.size());
        // A leaf's matrix is its draw item's transform, and its POSITION accessor has bounds.
        const uint32_t leaf = s.authored.bvh.leafNode[s.authored.bvh.leafCount() / 2];
        const tinygltf::Node& n = model.nodes.at(leaf);
        ASSERT_GE(n.mesh, 0);
        const DrawItem& d = s.drawItems[s.authored.leafDrawItems[s.authored.bvh.leafBegin[leaf]]];
        const glm::mat4& t = s.transforms[d.transform];
        if (t != glm::mat4(1.0f)) {
            ASSERT_EQ(n.matrix.size(), 16u);
            for (int k = 0; k < 16; ++k) EXPECT_FLOAT_EQ(static_cast<float>(n.matrix[k]), (&t[0][0])[k]);
        }
        const auto& prim = model.meshes[n.mesh].primitives.at(0);
        const tinygltf::Accessor& pos = model.accessors.at(prim.attributes.at("POSITION"));
        EXPECT_EQ(pos.minValues.size(), 3u);
        EXPECT_EQ(pos.maxValues.size(), 3u);
        EXPECT_EQ(prim.material, static_cast<int>(d.material));
    }
}

TEST(ExportGltf, GlbContainerIsWellFormed) {
    Scene s;
    ASSERT_TRUE(makeBuiltinScene("shopfloor", 1, s));
    const std::string glb = sceneToGlb(s);
    ASSERT_GE(glb.size(), 28u);
    uint32_t header[5];
    std::memcpy(header, glb.data(), sizeof header);
    EXPECT_EQ(header[0], 0x46546C67u);
    EXPECT_EQ(header[1], 2u);
    EXPECT_EQ(header[2], glb.size());
    EXPECT_EQ(header[3] % 4, 0u) << "chunks are 4-byte aligned";
    EXPECT_EQ(header[4], 0x4E4F534Au);
    const nlohmann::json j = nlohmann::json::parse(glb.substr(20, header[3]));
    EXPECT_EQ(j["asset"]["version"], "2.0");
    uint32_t bin[2];
    std::memcpy(bin, glb.data() + 20 + header[3], sizeof bin);
    EXPECT_EQ(bin[1], 0x004E4942u);
    EXPECT_GE(bin[0], j["buffers"][0]["byteLength"].get<uint32_t>());
}

}  // namespace
}  // namespace vfc
