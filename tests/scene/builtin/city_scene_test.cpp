// The city scale scene: its own executable because generating a million nodes takes ~40 s under
// AddressSanitizer; the sanitizer build labels it `soak` (see CMakeLists.txt).
#include "scene/builtin_scenes.h"

#include <gtest/gtest.h>

namespace vfc {
namespace {

Scene make(std::string_view name) {
    Scene s;
    EXPECT_TRUE(makeBuiltinScene(name, kDefaultSceneSeed, s)) << name;
    return s;
}

TEST(BuiltinScenes, CityHasAMillionInstancedNodes) {
    const Scene s = make("city");
    const CullHierarchy& h = s.authored.bvh;
    EXPECT_GE(h.nodeCount(), 1'000'000u);
    const auto error = h.validate();
    EXPECT_FALSE(error.has_value()) << *error;
    EXPECT_GE(h.maxDepth, 4);
    EXPECT_EQ(h.leafTrianglePrefix.back(), s.triangleCount);
    // Instanced: a few prototype meshes, one transform per building.
    EXPECT_LT(s.vertices.size(), 10'000u);
    EXPECT_LT(s.transforms.size(), s.drawItems.size());
    ASSERT_EQ(s.authored.leafDrawBegin.size(), h.leafCount() + 1);
    for (uint32_t l = 0; l < h.leafCount(); l += 997) {
        const DrawItem& d = s.drawItems[s.authored.leafDrawItems[s.authored.leafDrawBegin[l]]];
        const glm::mat4& m = s.transforms[d.transform];
        for (uint32_t k = 0; k < d.indexCount; ++k) {
            const glm::vec3 p{m * glm::vec4(s.vertices[d.baseVertex + s.indices[d.firstIndex + k]].position, 1.0f)};
            ASSERT_TRUE(contains(h.obb[h.leafNode[l]], p, 1e-3f)) << "leaf " << l;
            ASSERT_TRUE(contains(h.sphere[h.leafNode[l]], p, 1e-3f)) << "leaf " << l;
        }
    }
    Scene other;
    makeBuiltinScene("city", 2, other);
    EXPECT_EQ(other.authored.bvh.nodeCount(), h.nodeCount());
    EXPECT_NE(other.triangleCount, s.triangleCount) << "another seed gives other buildings";
}

}  // namespace
}  // namespace vfc
