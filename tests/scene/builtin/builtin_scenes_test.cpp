#include "scene/builtin_scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>

namespace vfc {
namespace {

Scene make(std::string_view name, uint64_t seed = kDefaultSceneSeed) {
    Scene s;
    EXPECT_TRUE(makeBuiltinScene(name, seed, s)) << name;
    return s;
}

// The paper's three cases: triangles ("polygons") and graph nodes, each to be met within 5 %.
struct Case {
    const char* name;
    double triangles, nodes;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }
constexpr Case kCases[] = {{"factory", 184000, 3800}, {"cell", 167000, 188}, {"shopfloor", 52000, 1274}};

class FactoryCase : public ::testing::TestWithParam<Case> {};

TEST_P(FactoryCase, CountsWithinFivePercentOfThePaperForSeveralSeeds) {
    const Case c = GetParam();
    for (uint64_t seed : {1, 2, 7, 12345}) {
        const Scene s = make(c.name, seed);
        EXPECT_NEAR(static_cast<double>(s.triangleCount), c.triangles, 0.05 * c.triangles) << c.name << " seed " << seed;
        EXPECT_NEAR(static_cast<double>(s.authored.bvh.nodeCount()), c.nodes, 0.05 * c.nodes) << c.name << " seed " << seed;
        EXPECT_EQ(s.authored.bvh.leafTrianglePrefix.back(), s.triangleCount);
    }
}

TEST_P(FactoryCase, HierarchyIsValidAndGroupedFourLevelsDeep) {
    const Scene s = make(GetParam().name);
    const CullHierarchy& h = s.authored.bvh;
    const auto error = h.validate();
    EXPECT_FALSE(error.has_value()) << *error;
    // root -> zones -> lines -> machines -> parts
    EXPECT_GE(h.maxDepth, 4);
    uint32_t zones = 0;
    for (uint32_t c = 1; c < h.nodeCount(); c = h.subtreeEnd[c]) {
        ++zones;
        EXPECT_FALSE(h.isLeaf(c)) << "a zone is a group";
    }
    EXPECT_GE(zones, 3u);
    for (uint32_t i = 0; i < h.nodeCount(); ++i) {
        if (!h.isLeaf(i)) continue;
        EXPECT_GE(h.depth[i], 2) << "parts belong to groups, never to the root";
        EXPECT_FALSE(h.aabb[i].empty()) << "every part has geometry";
    }
}

TEST_P(FactoryCase, LeafDrawItemsMapEveryLeafToItsOwnPart) {
    const Scene s = make(GetParam().name);
    const SceneHierarchy& sh = s.authored;
    ASSERT_EQ(sh.leafDrawBegin.size(), sh.bvh.leafCount() + 1);
    EXPECT_EQ(sh.leafDrawBegin.front(), 0u);
    EXPECT_EQ(sh.leafDrawBegin.back(), sh.leafDrawItems.size());
    std::set<uint32_t> seen;
    for (uint32_t l = 0; l < sh.bvh.leafCount(); ++l) {
        ASSERT_EQ(sh.leafDrawBegin[l + 1] - sh.leafDrawBegin[l], 1u) << "one part per leaf";
        const uint32_t item = sh.leafDrawItems[sh.leafDrawBegin[l]];
        ASSERT_LT(item, s.drawItems.size());
        EXPECT_TRUE(seen.insert(item).second) << "item " << item << " drawn by two leaves";
        const DrawItem& d = s.drawItems[item];
        EXPECT_EQ(sh.bvh.leafTriangles[l], d.indexCount / 3);
        // The leaf's box holds the item's world-space vertices.
        const glm::mat4& m = s.transforms[d.transform];
        const Aabb& box = sh.bvh.aabb[sh.bvh.leafNode[l]];
        for (uint32_t k = 0; k < d.indexCount; k += 7) {
            const glm::vec3 p{m * glm::vec4(s.vertices[d.baseVertex + s.indices[d.firstIndex + k]].position, 1.0f)};
            ASSERT_TRUE(contains(box, Aabb{p, p}, 1e-4f)) << "leaf " << l;
        }
    }
    EXPECT_EQ(seen.size(), s.drawItems.size());
}

TEST_P(FactoryCase, GeometryIsWellFormedAndWoundOutwards) {
    const Scene s = make(GetParam().name);
    size_t facing = 0, total = 0;
    for (const DrawItem& d : s.drawItems) {
        ASSERT_LT(d.material, s.materials.size());
        ASSERT_LT(d.transform, s.transforms.size());
        ASSERT_LE(d.firstIndex + d.indexCount, s.indices.size());
        for (uint32_t k = 0; k < d.indexCount; k += 3) {
            const Vertex* v[3];
            for (int j = 0; j < 3; ++j) {
                const uint32_t idx = d.baseVertex + s.indices[d.firstIndex + k + j];
                ASSERT_LT(idx, s.vertices.size());
                v[j] = &s.vertices[idx];
            }
            const glm::vec3 n = glm::cross(v[1]->position - v[0]->position, v[2]->position - v[0]->position);
            if (glm::length(n) < 1e-9f) continue;
            ++total;
            // Counter-clockwise seen from where the normals point: front faces face outwards.
            if (glm::dot(n, v[0]->normal + v[1]->normal + v[2]->normal) > 0) ++facing;
        }
    }
    EXPECT_EQ(facing, total);
    for (const Vertex& v : s.vertices) ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-3f);
}

TEST_P(FactoryCase, DeterministicFromTheSeed) {
    const Scene a = make(GetParam().name, 5), b = make(GetParam().name, 5), c = make(GetParam().name, 6);
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    EXPECT_EQ(a.transforms, b.transforms);
    EXPECT_EQ(a.indices, b.indices);
    EXPECT_EQ(a.authored.bvh.subtreeEnd, b.authored.bvh.subtreeEnd);
    EXPECT_EQ(0, std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(Vertex)));
    EXPECT_NE(a.transforms, c.transforms) << "another seed places things differently";
}

TEST_P(FactoryCase, ViewpointStandsAtOneEndAtEyeHeightLookingAlongTheHall) {
    const Scene s = make(GetParam().name);
    ASSERT_FALSE(s.viewpoints.empty());
    const Viewpoint& v = s.viewpoints.front();
    EXPECT_NEAR(v.pose.position.y, 1.7, 0.05);
    const Aabb& hall = s.authored.bvh.aabb[0];
    EXPECT_LT(v.pose.position.x, hall.min.x + 0.1 * (hall.max.x - hall.min.x)) << "at the start of the hall";
    EXPECT_GT(v.pose.forward().x, 0.9) << "looking down the hall (+X)";
    EXPECT_NEAR(glm::length(v.pose.orientation), 1.0, 1e-9);
    EXPECT_EQ(s.source, "builtin:" + std::string(GetParam().name));
    EXPECT_EQ(s.name, GetParam().name);
    EXPECT_EQ(s.rebuilt.bvh.nodeCount(), 0u);
}

INSTANTIATE_TEST_SUITE_P(PaperCases, FactoryCase, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(BuiltinScenes, NamesAndUnknownNames) {
    const auto names = builtinSceneNames();
    EXPECT_EQ(names, (std::vector<std::string_view>{"factory", "cell", "shopfloor", "city"}));
    Scene s;
    s.name = "untouched";
    EXPECT_FALSE(makeBuiltinScene("no-such-scene", 1, s));
    EXPECT_EQ(s.name, "untouched");
    EXPECT_EQ(kDefaultSceneName, "factory");
}

}  // namespace
}  // namespace vfc
