#include "gltf_test_support.h"

#include "scene/loader/scene_loader.h"

#include <unistd.h>

#include <fstream>

namespace vfc::test {
namespace {

void expectConsistentHierarchy(const Scene& scene, const SceneHierarchy& h, const char* which) {
    SCOPED_TRACE(which);
    const CullHierarchy& b = h.bvh;
    ASSERT_GT(b.nodeCount(), 0u) << "a hierarchy always has a root";
    const auto problem = b.validate();
    ASSERT_FALSE(problem.has_value()) << *problem;
    const float tol = 1e-5f * (b.coordinateBound + 1.0f);
    for (uint32_t i = 1; i < b.nodeCount(); ++i) {
        const auto p = static_cast<uint32_t>(b.parent[i]);
        EXPECT_TRUE(contains(b.aabb[p], b.aabb[i], tol)) << "AABB of node " << i;
        EXPECT_TRUE(contains(b.obb[p], b.obb[i], tol)) << "OBB of node " << i;
        EXPECT_TRUE(contains(b.sphere[p], b.sphere[i], tol)) << "sphere of node " << i;
    }
    ASSERT_EQ(h.leafDrawBegin.size(), b.leafCount() + 1);
    ASSERT_EQ(h.leafDrawBegin.back(), h.leafDrawItems.size());
    std::vector<int> seen(scene.drawItems.size(), 0);
    for (uint32_t l = 0; l < b.leafCount(); ++l) {
        const uint32_t node = b.leafNode[l];
        uint64_t triangles = 0;
        for (uint32_t k = h.leafDrawBegin[l]; k < h.leafDrawBegin[l + 1]; ++k) {
            const uint32_t d = h.leafDrawItems[k];
            ASSERT_LT(d, scene.drawItems.size());
            ++seen[d];
            const DrawItem& item = scene.drawItems[d];
            triangles += item.indexCount / 3;
            for (const glm::vec3& p : worldPoints(scene, item)) {
                ASSERT_TRUE(contains(b.aabb[node], Aabb{p, p}, tol)) << "leaf " << l << " AABB misses a vertex";
                ASSERT_TRUE(contains(b.obb[node], p, tol)) << "leaf " << l << " OBB misses a vertex";
                ASSERT_TRUE(contains(b.sphere[node], p, tol)) << "leaf " << l << " sphere misses a vertex";
            }
        }
        EXPECT_EQ(triangles, b.leafTriangles[l]) << "leaf " << l;
    }
    for (size_t d = 0; d < seen.size(); ++d) EXPECT_EQ(seen[d], 1) << "draw item " << d;
    EXPECT_EQ(b.trianglesInLeafRange(0, b.leafCount()), scene.triangleCount);
}

}  // namespace

TempDir::TempDir()
    : path_(std::filesystem::temp_directory_path() / ("vfc_gltf_test_" + std::to_string(::getpid()) + "_" +
                                                      testing::UnitTest::GetInstance()->current_test_info()->name())) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
    std::error_code ignored;  // a destructor must not throw; a leftover temp folder is harmless
    std::filesystem::remove_all(path_, ignored);
}

std::filesystem::path TempDir::write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

std::vector<glm::vec3> worldPoints(const Scene& scene, const DrawItem& item) {
    const glm::mat4& m = scene.transforms[item.transform];
    std::vector<glm::vec3> points;
    points.reserve(item.indexCount);
    for (uint32_t i = item.firstIndex; i < item.firstIndex + item.indexCount; ++i)
        points.emplace_back(m * glm::vec4(scene.vertices[item.baseVertex + scene.indices[i]].position, 1.0f));
    return points;
}

void expectConsistentScene(const Scene& scene) {
    uint64_t triangles = 0;
    for (const DrawItem& d : scene.drawItems) {
        ASSERT_EQ(d.indexCount % 3, 0u);
        ASSERT_LE(uint64_t(d.firstIndex) + d.indexCount, scene.indices.size());
        ASSERT_LT(d.material, scene.materials.size());
        ASSERT_LT(d.transform, scene.transforms.size());
        for (uint32_t i = d.firstIndex; i < d.firstIndex + d.indexCount; ++i)
            ASSERT_LT(uint64_t(d.baseVertex) + scene.indices[i], scene.vertices.size());
        triangles += d.indexCount / 3;
    }
    EXPECT_EQ(triangles, scene.triangleCount);
    for (const Material& m : scene.materials) EXPECT_LT(m.texture, int32_t(scene.textures.size()));
    for (const Texture& t : scene.textures) EXPECT_EQ(t.rgba.size(), size_t(t.width) * t.height * 4);
    expectConsistentHierarchy(scene, scene.authored, "authored");
    expectConsistentHierarchy(scene, scene.rebuilt, "rebuilt");
}

void expectLoadOutcome(const std::string& file, Outcome outcome, const std::string& reason) {
    Scene scene;
    std::vector<std::string> warnings;
    const auto err = loadScene(file, {}, scene, warnings);
    if (outcome == Outcome::Fatal) {
        ASSERT_TRUE(err.has_value()) << "expected a refusal; warnings: " << testing::PrintToString(warnings);
        EXPECT_EQ(err->rfind(file + ": ", 0), 0u) << "names the file: " << *err;
        EXPECT_EQ(err->find('\n'), std::string::npos) << "one line: " << *err;
        EXPECT_NE(err->find(reason), std::string::npos) << *err;
    } else {
        ASSERT_FALSE(err.has_value()) << *err;
        bool found = false;
        for (const auto& w : warnings) found = found || w.find(reason) != std::string::npos;
        EXPECT_TRUE(found) << "no warning contains '" << reason << "': " << testing::PrintToString(warnings);
        expectConsistentScene(scene);
    }
}

}  // namespace vfc::test
