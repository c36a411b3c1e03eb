// The scaling study's generated scenes (scene/builtin_scenes.h makeScalingScene): the city grown
// or shrunk in whole blocks, random boxes under a binary Morton hierarchy. The sizes here are
// small; `vfcview bench --scaling` builds the large ones.
#include "scene/builtin/builtin_generators.h"
#include "scene/builtin_scenes.h"
#include "scene_checks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace vfc {
namespace {

// A block: its node, a street and a sidewalk leaf, 16 buildings of a node and three leaves.
constexpr uint32_t kNodesPerBlock = 1 + 2 + 16 * 4;

TEST(ScalingScenes, CitiesGrowInWholeBlocksAndPartialDistricts) {
    for (const int blocks : {1, 4, 8, 9, 17}) {
        Scene s;
        makeCityOfBlocks(kDefaultSceneSeed, blocks, s);
        const CullHierarchy& h = s.authored.bvh;
        const uint32_t districts = static_cast<uint32_t>((blocks + 7) / 8);  // 8 x 8 blocks each, the last partial
        const uint32_t b2 = static_cast<uint32_t>(blocks * blocks);
        EXPECT_EQ(h.leafCount(), 50 * b2) << blocks;
        EXPECT_EQ(h.nodeCount(), 1 + districts * districts + kNodesPerBlock * b2) << blocks;
        test::expectLeavesEncloseTheirGeometry(s, 7);
        // The city stays centred on the origin, 100 m a block.
        EXPECT_NEAR(h.aabb[0].min.x, -50.0f * static_cast<float>(blocks), 1.0f) << blocks;
        EXPECT_NEAR(h.aabb[0].max.z, 50.0f * static_cast<float>(blocks), 1.0f) << blocks;
    }
}

TEST(ScalingScenes, RequestedLeavesPickTheNearestSquareOfBlocks) {
    Scene s;
    makeScalingScene(ScalingFamily::City, 1000, 1, s);  // sqrt(1000 / 50) = 4.5 -> 4 blocks a side
    EXPECT_EQ(s.authored.bvh.leafCount(), 800u);
    makeScalingScene(ScalingFamily::City, 1, 1, s);  // never empty
    EXPECT_EQ(s.authored.bvh.leafCount(), 50u);
}

TEST(ScalingScenes, RandomBoxesFormABalancedBinaryHierarchy) {
    for (const uint32_t n : {1u, 2u, 3u, 1000u, 4097u}) {
        Scene s;
        makeScalingScene(ScalingFamily::RandomBoxes, n, 5, s);
        const CullHierarchy& h = s.authored.bvh;
        ASSERT_EQ(h.leafCount(), n);
        EXPECT_EQ(h.nodeCount(), n == 1 ? 2u : 2 * n - 1) << "a root over one box, else a full binary tree";
        EXPECT_LE(h.maxDepth, n == 1 ? 1 : static_cast<int>(std::ceil(std::log2(static_cast<double>(n))))) << n;
        test::expectLeavesEncloseTheirGeometry(s, 1);
        for (uint32_t i = 0; i < h.nodeCount(); ++i)
            if (!h.isLeaf(i)) {
                // Inner nodes: two children (the one-box root: one).
                uint32_t children = 0;
                for (uint32_t c = i + 1; c < h.subtreeEnd[i]; c = h.subtreeEnd[c]) ++children;
                ASSERT_EQ(children, n == 1 ? 1u : 2u) << "node " << i;
            }
    }
}

TEST(ScalingScenes, RandomBoxesAreAsDenseAsTheCityAndRotatedBoxesKeepTightObbs) {
    Scene s;
    makeScalingScene(ScalingFamily::RandomBoxes, 20000, 3, s);
    const CullHierarchy& h = s.authored.bvh;
    const glm::vec3 extent = h.aabb[0].max - h.aabb[0].min;
    EXPECT_NEAR(extent.x * extent.z / 20000.0f, 200.0f, 20.0f) << "m² of ground per leaf";
    // An OBB is its scaled cube: its volume is the box's, never more than the AABB's.
    double obbVolume = 0, aabbVolume = 0;
    for (uint32_t l = 0; l < h.leafCount(); ++l) {
        const uint32_t node = h.leafNode[l];
        const glm::vec3 e = h.aabb[node].max - h.aabb[node].min;
        obbVolume += 8.0 * h.obb[node].half.x * h.obb[node].half.y * h.obb[node].half.z;
        aabbVolume += static_cast<double>(e.x) * e.y * e.z;
    }
    EXPECT_LT(obbVolume, 0.85 * aabbVolume) << "random turns about y make the AABBs looser than the OBBs";
    Scene again, other;
    makeScalingScene(ScalingFamily::RandomBoxes, 20000, 3, again);
    makeScalingScene(ScalingFamily::RandomBoxes, 20000, 4, other);
    EXPECT_EQ(again.authored.bvh.aabb[0].min, h.aabb[0].min) << "deterministic from the seed";
    EXPECT_NE(other.authored.bvh.aabb[1].min, h.aabb[1].min);
}

TEST(ScalingScenes, FamilyNamesRoundTrip) {
    for (const ScalingFamily f : {ScalingFamily::City, ScalingFamily::RandomBoxes})
        EXPECT_EQ(parseScalingFamily(scalingFamilyName(f)), f);
    EXPECT_FALSE(parseScalingFamily("towers"));
    std::string list;  // what the messages say is what the parser takes
    for (const auto& [family, name] : kScalingFamilyNames) list += (list.empty() ? "" : ", ") + std::string(name);
    EXPECT_EQ(list, kScalingFamilyList);
}

}  // namespace
}  // namespace vfc
