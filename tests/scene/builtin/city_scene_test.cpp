// The city scale scene: its own executable because generating a million nodes takes ~40 s under
// AddressSanitizer; the sanitizer build labels it `soak` (see CMakeLists.txt).
#include "scene/builtin/builtin_generators.h"
#include "scene/builtin_scenes.h"
#include "scene_checks.h"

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
    EXPECT_GE(h.maxDepth, 4);
    // Instanced: a few prototype meshes, one transform per building.
    EXPECT_LT(s.vertices.size(), 10'000u);
    EXPECT_LT(s.transforms.size(), s.drawItems.size());
    test::expectLeavesEncloseTheirGeometry(s, 997);
    Scene other;
    makeBuiltinScene("city", 2, other);
    EXPECT_EQ(other.authored.bvh.nodeCount(), h.nodeCount());
    EXPECT_NE(other.triangleCount, s.triangleCount) << "another seed gives other buildings";
}

// The scaling study's city of 128 blocks a side is the built-in city, box for box.
TEST(BuiltinScenes, TheScalingCityOfTheBuiltInSizeIsTheCity) {
    const Scene city = make("city");
    Scene grown;
    makeScalingScene(ScalingFamily::City, 50ull * kCityBlocksPerSide * kCityBlocksPerSide, kDefaultSceneSeed, grown);
    const CullHierarchy &a = city.authored.bvh, &b = grown.authored.bvh;
    ASSERT_EQ(a.nodeCount(), b.nodeCount());
    EXPECT_EQ(city.triangleCount, grown.triangleCount);
    for (uint32_t i = 0; i < a.nodeCount(); i += 1009) {
        ASSERT_EQ(a.subtreeEnd[i], b.subtreeEnd[i]) << i;
        ASSERT_EQ(a.aabb[i].min, b.aabb[i].min) << i;
        ASSERT_EQ(a.aabb[i].max, b.aabb[i].max) << i;
        ASSERT_EQ(a.obb[i].half, b.obb[i].half) << i;
    }
}

}  // namespace
}  // namespace vfc
