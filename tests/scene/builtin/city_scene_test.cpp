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

// The scaling study's city at the built-in size has the built-in city's counts (as documented
// in city_scene.cpp before the two shared a generator).
TEST(BuiltinScenes, TheScalingCityOfTheBuiltInSizeHasTheCitysCounts) {
    Scene grown;
    makeScalingScene(ScalingFamily::City, 50ull * kCityBlocksPerSide * kCityBlocksPerSide, kDefaultSceneSeed, grown);
    EXPECT_EQ(grown.authored.bvh.nodeCount(), 1'097'985u);
    EXPECT_EQ(grown.authored.bvh.leafCount(), 819'200u);
}

}  // namespace
}  // namespace vfc
