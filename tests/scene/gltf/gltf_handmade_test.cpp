// A small glTF written by the test (embedded base64 buffer, and the same as .glb): a matrix node,
// a TRS node, a sparse accessor, a non-indexed primitive and a line primitive; the imported world
// positions must be exactly where the transforms put them. Also: URIs that leave the model's
// folder, directories, and loadScene's errors.

#include "gltf_test_support.h"
#include "handmade_model.h"

#include "scene/gltf/gltf_importer.h"
#include "scene/loader/scene_loader.h"

#include <algorithm>
#include <array>
#include <cstring>

namespace vfc {
namespace {

namespace fs = std::filesystem;

using test::bufferBytes;
using test::glbBytes;
using test::modelJson;
using test::TempDir;

using Triangle = std::array<glm::vec3, 3>;

std::vector<Triangle> worldTriangles(const Scene& s) {
    std::vector<Triangle> out;
    for (const DrawItem& d : s.drawItems) {
        const auto p = test::worldPoints(s, d);
        for (size_t i = 0; i + 2 < p.size(); i += 3) out.push_back({p[i], p[i + 1], p[i + 2]});
    }
    return out;
}

void expectHandmadeGeometry(const Scene& s, const std::vector<std::string>& warnings) {
    const std::vector<Triangle> expected = {
        {glm::vec3(10, 0, 0), glm::vec3(11, 0, 0), glm::vec3(10, 1, 0)},   // matrix node
        {glm::vec3(10, 2, 0), glm::vec3(10, 12, 0), glm::vec3(8, 2, 0)},   // TRS node, sparse (5,0,0)
        {glm::vec3(10, 0, 1), glm::vec3(11, 0, 1), glm::vec3(10, 1, 1)}};  // non-indexed, under the matrix
    const auto got = worldTriangles(s);
    ASSERT_EQ(got.size(), expected.size());
    for (size_t t = 0; t < expected.size(); ++t)
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[t][k][c], expected[t][k][c], 1e-5f) << "triangle " << t;
    EXPECT_EQ(s.triangleCount, 3u);
    // The line primitive is skipped with a warning.
    EXPECT_TRUE(std::any_of(warnings.begin(), warnings.end(),
                            [](const std::string& w) { return w.find("mode 1") != std::string::npos; }));
    // Authored: the matrix node (the one root, with children, so a group) -> {its primitive's
    // leaf, the trs node, the plain node}; childless nodes drawing one primitive (the plain node's
    // line primitive is skipped) are leaves themselves.
    EXPECT_EQ(s.authored.bvh.nodeCount(), 4u);
    EXPECT_EQ(s.authored.bvh.leafCount(), 3u);
    EXPECT_EQ(s.authored.bvh.maxDepth, 1);
    EXPECT_EQ(s.authored.bvh.nodePayload[0], 0u) << "a group's payload is its glTF node";
    test::expectConsistentScene(s);
}

TEST(HandmadeGltf, EmbeddedBufferGivesExactWorldPositions) {
    TempDir dir;
    const auto file = dir.write("model.gltf", test::embeddedModelJson());
    Scene scene;
    std::vector<std::string> warnings;
    const auto err = importGltf(file, scene, warnings);
    ASSERT_FALSE(err.has_value()) << *err;
    expectHandmadeGeometry(scene, warnings);
}

// Vertices 5·10^6 m out, brought back to the origin by the node's translation: the triangle is
// drawn at the origin, but a GPU's sum of m * p rounds at the scale of its terms (a ulp of 5·10^6
// is 0.5 m), so every volume holds the triangle with that much to spare on every side.
TEST(HandmadeGltf, VolumesHoldWhereAGpuMayPlaceFarOutVertices) {
    std::vector<uint8_t> buffer;
    test::put<float>(buffer, {5e6f, 0, 0, 5e6f + 1, 0, 0, 5e6f, 1, 0});
    const std::string json = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
"nodes":[{"translation":[-5000000,0,0],"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
"buffers":[{"uri":"data:application/octet-stream;base64,)" + test::base64(buffer) + R"(","byteLength":36}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[5000000,0,0],"max":[5000001,1,0]}]})";
    TempDir dir;
    Scene scene;
    std::vector<std::string> warnings;
    const auto err = importGltf(dir.write("far.gltf", json), scene, warnings);
    ASSERT_FALSE(err.has_value()) << *err;
    // 8 units of 2^-24 of 5·10^6 m: how far apart two float evaluations of m * p may fall.
    const float spread = 8.0f * 0x1p-24f * 5e6f;
    for (const SceneHierarchy* h : {&scene.authored, &scene.rebuilt}) {
        ASSERT_GT(h->bvh.nodeCount(), 0u);
        const uint32_t leaf = h->bvh.leafNode[0];
        const Aabb& box = h->bvh.aabb[leaf];
        EXPECT_LE(box.min.x, -spread);
        EXPECT_GE(box.max.x, 1.0f + spread);
        EXPECT_LE(box.min.z, -spread);
        EXPECT_GE(box.max.z, spread);
        EXPECT_LT(box.max.x, 10.0f) << "grown by metres, not more";
        const Obb& obb = h->bvh.obb[leaf];
        for (const glm::vec3 p : {glm::vec3(-spread, -spread, -spread), glm::vec3(1 + spread, spread, spread),
                                  glm::vec3(spread, 1 + spread, -spread)}) {
            const glm::vec3 local = glm::transpose(obb.axes) * (p - obb.center);
            for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(local[k]), obb.half[k] * 1.0001f) << "OBB axis " << k;
        }
        const Sphere& sphere = h->bvh.sphere[leaf];
        EXPECT_LE(glm::length(glm::vec3(1 + spread, spread, spread) - sphere.center), sphere.radius);
        EXPECT_EQ(h->bvh.validate(), std::nullopt);
    }
}

TEST(HandmadeGltf, GlbGivesTheSameScene) {
    TempDir dir;
    const auto bytes = glbBytes();
    const auto file = dir.write("model.glb", std::string(bytes.begin(), bytes.end()));
    Scene scene;
    std::vector<std::string> warnings;
    const auto err = importGltf(file, scene, warnings);
    ASSERT_FALSE(err.has_value()) << *err;
    expectHandmadeGeometry(scene, warnings);
}

TEST(HandmadeGltf, ExternalBufferInsideTheFolderLoads) {
    TempDir dir;
    const auto bytes = bufferBytes();
    dir.write("model/data/buffer.bin", std::string(bytes.begin(), bytes.end()));
    const auto file = dir.write("model/model.gltf", modelJson("data/../data/buffer.bin"));
    Scene scene;
    std::vector<std::string> warnings;
    const auto err = importGltf(file, scene, warnings);
    ASSERT_FALSE(err.has_value()) << *err;
    expectHandmadeGeometry(scene, warnings);
}

// URIs tinygltf would follow (or abort on) are refused with the reason.
TEST(HandmadeGltf, UrisOutsideTheFolderAreRefused) {
    TempDir dir;
    const auto bytes = bufferBytes();
    dir.write("outside.bin", std::string(bytes.begin(), bytes.end()));
    fs::create_directories(dir.path() / "model/subdir");
    const std::pair<std::string, std::string> cases[] = {
        {"../outside.bin", "leaves the model's folder"},
        {"%2E%2E/outside.bin", "leaves the model's folder"},
        {(dir.path() / "outside.bin").string(), "absolute path"},
        {"subdir", "is not a regular file"},
        {".", "is not a regular file"},
        {"", "empty or missing URI"},
        {"~/outside.bin", "cannot open '~/outside.bin'"},
        {"file:///etc/hostname", "not a relative file reference"},
    };
    for (const auto& [uri, reason] : cases) {
        SCOPED_TRACE(uri);
        const auto file = dir.write("model/model.gltf", modelJson(uri));
        Scene scene;
        std::vector<std::string> warnings;
        const auto err = loadScene(file.string(), {}, scene, warnings);
        ASSERT_TRUE(err.has_value());
        EXPECT_NE(err->find(reason), std::string::npos) << *err;
    }
}

// Damage that the corpus cannot reach past tinygltf, applied to the hand-made file.
TEST(HandmadeGltf, CorruptionsAreRefused) {
    struct Edit {
        const char* from;
        const char* to;
        const char* reason;
    };
    const Edit edits[] = {
        {R"("sparse":{"count":1)", R"("sparse":{"count":4)", "accessor 2: sparse count 4 is out of range"},
        {R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]})",
         R"({"bufferView":0,"byteOffset":2,"componentType":5126,"count":3,"type":"VEC3"})",
         "accessor 0: byteOffset 2 is not a multiple of the component size 4"},
        {R"({"bufferView":4,"componentType":5126,"count":3)", R"({"bufferView":4,"componentType":5126,"count":4)",
         "accessor 3 (byteOffset 0, count 4, stride 12) does not fit bufferView 4 (byteLength 36)"},
        {R"("byteOffset":96,"byteLength":24)", R"("byteOffset":96,"byteLength":28)",
         "bufferView 5 (byteOffset 96, byteLength 28) does not fit buffer 0 (byteLength 120)"},
        {R"({"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"})",
         R"({"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR","normalized":true})",
         "has the invalid format {SCALAR, UNSIGNED_SHORT}"},
        {R"({"name":"plain","mesh":2})", R"({"name":"plain","mesh":2,"children":[0]})", "node loop"},
        {R"("mesh":2})", R"("mesh":7})", "node 2: unresolved reference to mesh 7"},
        {R"("extensionsRequired":[])", R"("extensionsRequired":["EXT_meshopt_compression"])",
         "requires extension EXT_meshopt_compression"},
    };
    TempDir dir;
    const std::string good = test::embeddedModelJson();
    for (const auto& e : edits) {
        SCOPED_TRACE(e.reason);
        std::string json = good;
        if (std::string(e.from) == R"("extensionsRequired":[])") json.insert(1, R"("extensionsRequired":[],)");
        const auto at = json.find(e.from);
        ASSERT_NE(at, std::string::npos);
        json.replace(at, std::strlen(e.from), e.to);
        const auto file = dir.write("model.gltf", json);
        Scene scene;
        std::vector<std::string> warnings;
        const auto err = importGltf(file, scene, warnings);
        ASSERT_TRUE(err.has_value());
        EXPECT_NE(err->find(e.reason), std::string::npos) << *err;
    }
}

TEST(SceneLoader, ReportsUnknownNamesAndMissingFiles) {
    Scene scene;
    std::vector<std::string> warnings;
    EXPECT_EQ(loadScene("no-such-scene", {}, scene, warnings),
              std::optional<std::string>("no-such-scene: not a built-in scene name or a .gltf/.glb file"));
    EXPECT_EQ(loadScene("/nonexistent/x.gltf", {}, scene, warnings),
              std::optional<std::string>("/nonexistent/x.gltf: cannot open (No such file or directory)"));
    EXPECT_EQ(loadScene("/nonexistent/x.GLB", {}, scene, warnings),
              std::optional<std::string>("/nonexistent/x.GLB: cannot open (No such file or directory)"));
    TempDir dir;
    fs::create_directories(dir.path() / "d.gltf");
    const auto err = loadScene((dir.path() / "d.gltf").string(), {}, scene, warnings);
    ASSERT_TRUE(err.has_value());
    EXPECT_NE(err->find("Is a directory"), std::string::npos) << *err;
}

}  // namespace
}  // namespace vfc
