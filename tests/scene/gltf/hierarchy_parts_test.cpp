// The pieces of the rebuilt hierarchy on their own: triangle chunking and the item BVH.

#include "../hierarchy_equality.h"
#include "scene/gltf/bvh_builder.h"
#include "scene/gltf/triangle_chunks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace vfc {
namespace {

TEST(TriangleChunks, KeepsEveryTriangleAndBoundsChunkSize) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-10.0f, 10.0f);
    std::vector<Vertex> vertices(3000);
    for (auto& v : vertices) v.position = glm::vec3(u(rng), u(rng), u(rng) * 0.1f);
    std::vector<uint32_t> indices;
    for (uint32_t t = 0; t < 1000 * 9 + 5; ++t) indices.push_back(rng() % 3000 / 3 * 3 + t % 3);
    indices.resize(indices.size() / 3 * 3);
    auto sortedTriangles = [](const std::vector<uint32_t>& idx) {
        std::vector<std::array<uint32_t, 3>> t;
        for (size_t i = 0; i < idx.size(); i += 3) t.push_back({idx[i], idx[i + 1], idx[i + 2]});
        std::sort(t.begin(), t.end());
        return t;
    };
    const auto before = sortedTriangles(indices);
    const auto chunks = chunkTriangles(vertices, indices, 700);
    EXPECT_EQ(sortedTriangles(indices), before) << "triangles are only reordered";
    ASSERT_GE(chunks.size(), 2u);
    EXPECT_EQ(chunks.front(), 0u);
    EXPECT_EQ(chunks.back(), indices.size() / 3);
    for (size_t c = 0; c + 1 < chunks.size(); ++c) {
        EXPECT_LT(chunks[c], chunks[c + 1]);
        EXPECT_LE(chunks[c + 1] - chunks[c], 700u);
    }
    EXPECT_LE(chunks.size() - 1, (indices.size() / 3 + 699) / 700 + 1) << "chunks are nearly full";
}

TEST(TriangleChunks, SmallListIsOneChunk) {
    std::vector<Vertex> vertices(3);
    std::vector<uint32_t> indices = {0, 1, 2};
    EXPECT_EQ(chunkTriangles(vertices, indices, 4), (std::vector<uint32_t>{0, 1}));
}

// Every item is drawn by exactly one leaf; a leaf's triangles are its items'; the tree is valid.
void expectEveryItemOnce(const SceneHierarchy& sh, const std::vector<BvhItem>& items) {
    const CullHierarchy& h = sh.bvh;
    ASSERT_FALSE(h.validate().has_value()) << *h.validate();
    ASSERT_EQ(sh.leafDrawBegin.size(), h.leafCount() + 1);
    std::vector<uint32_t> drawn;
    for (uint32_t l = 0; l < h.leafCount(); ++l) {
        uint32_t triangles = 0;
        ASSERT_LT(sh.leafDrawBegin[l], sh.leafDrawBegin[l + 1]) << "leaf " << l << " draws nothing";
        EXPECT_EQ(h.nodePayload[h.leafNode[l]], sh.leafDrawItems[sh.leafDrawBegin[l]]) << "a leaf's payload is its first item";
        for (uint32_t k = sh.leafDrawBegin[l]; k < sh.leafDrawBegin[l + 1]; ++k) {
            const uint32_t item = sh.leafDrawItems[k];  // payload = item index here
            drawn.push_back(item);
            triangles += items[item].triangles;
            EXPECT_TRUE(contains(h.aabb[h.leafNode[l]], items[item].aabb)) << "leaf " << l << " item " << item;
            // (validate()'s tolerance: a box's own corners, computed in float, stick out of it by
            // a few ulps of the coordinates)
            const float tol = 1e-5f * (h.coordinateBound + 1.0f);
            EXPECT_TRUE(contains(h.sphere[h.leafNode[l]], items[item].sphere, tol)) << "leaf " << l << " item " << item;
            EXPECT_TRUE(contains(h.obb[h.leafNode[l]], items[item].obb, tol)) << "leaf " << l << " item " << item;
        }
        EXPECT_EQ(h.leafTriangles[l], triangles);
    }
    std::sort(drawn.begin(), drawn.end());
    ASSERT_EQ(drawn.size(), items.size());
    for (uint32_t i = 0; i < drawn.size(); ++i) EXPECT_EQ(drawn[i], i);
}

TEST(ItemBvh, LargeItemsGetALeafEachAndTheTreeIsValid) {
    std::vector<BvhItem> items;
    for (uint32_t i = 0; i < 37; ++i) {
        const glm::vec3 p(float(i % 7) * 3.0f, float(i / 7) * 2.0f, 0.0f);
        Aabb box{p, p + glm::vec3(1.0f)};
        items.push_back(BvhItem{box, obbFromAabb(box), sphereAround(box), kMaxLeafTriangles + i, i});
    }
    const SceneHierarchy sh = buildItemBvh(items);
    expectEveryItemOnce(sh, items);
    EXPECT_EQ(sh.bvh.leafCount(), items.size()) << "items over the small-leaf triangle limit are never grouped";
    EXPECT_LE(sh.bvh.maxDepth, 12) << "SAH splits of a grid stay shallow";
}

// One-triangle items on a grid, like a flat file's nodes: neighbours share leaves where the SAH
// says a leaf is cheaper, never more than kMaxLeafItems, and far-apart ones never.
TEST(ItemBvh, SmallNeighboursShareLeavesWithinTheLimits) {
    std::vector<BvhItem> items;
    for (uint32_t i = 0; i < 400; ++i) {
        const glm::vec3 p(float(i % 20) * 2.0f, 0.0f, float(i / 20) * 2.0f);
        Aabb box{p, p + glm::vec3(1.0f, 1.0f, 0.0f)};
        items.push_back(BvhItem{box, obbFromAabb(box), sphereAround(box), 1, i});
    }
    Aabb lonely{glm::vec3(1000.0f), glm::vec3(1001.0f)};  // far from the grid
    items.push_back(BvhItem{lonely, obbFromAabb(lonely), sphereAround(lonely), 1, 400});
    const SceneHierarchy sh = buildItemBvh(items);
    expectEveryItemOnce(sh, items);
    size_t shared = 0;
    for (uint32_t l = 0; l < sh.bvh.leafCount(); ++l) {
        const uint32_t n = sh.leafDrawBegin[l + 1] - sh.leafDrawBegin[l];
        EXPECT_LE(n, kMaxLeafItems);
        if (n > 1) ++shared;
        if (std::find(sh.leafDrawItems.begin() + sh.leafDrawBegin[l], sh.leafDrawItems.begin() + sh.leafDrawBegin[l + 1],
                      400u) != sh.leafDrawItems.begin() + sh.leafDrawBegin[l + 1])
            EXPECT_EQ(n, 1u) << "the far item has a leaf of its own";
    }
    EXPECT_GT(shared, 100u) << "grid neighbours share leaves";
    EXPECT_LT(sh.bvh.nodeCount(), 2 * items.size() - 1 - 200) << "fewer nodes than one leaf per item";
}

// Boxes so large that their areas overflow a float (a fuzzed file made them): every split's cost
// was infinite, none was chosen, and the build never ended. Now it ends, valid, exact or binned.
TEST(ItemBvh, BoxesTooLargeForAFloatAreaStillBuild) {
    for (const uint32_t count : {3u, 5000u}) {
        SCOPED_TRACE(count);
        std::vector<BvhItem> items;
        for (uint32_t i = 0; i < count; ++i) {
            const float big = i % 2 ? 3.0e38f : 8.3e35f;
            Aabb box{glm::vec3(-big, 0.0f, float(i)), glm::vec3(big, 1.8e25f, float(i) + 1.0f)};
            items.push_back(BvhItem{box, obbFromAabb(box), sphereAround(box), kMaxLeafTriangles, i});
        }
        const SceneHierarchy sh = buildItemBvh(items);
        ASSERT_EQ(sh.bvh.leafCount(), count);
        EXPECT_EQ(sh.bvh.nodeCount(), 2 * count - 1);
    }
}

// The root's subtrees built on two threads and spliced give the tree one thread builds, bit for
// bit: small and large items, clusters and outliers, binned and exactly swept ranges.
TEST(ItemBvh, TwoThreadsBuildTheSameTreeAsOne) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<BvhItem> items;
    for (uint32_t i = 0; i < 6000; ++i) {
        const glm::vec3 cluster(float(i % 5) * 40.0f, 0.0f, float(i % 3) * 25.0f);
        const glm::vec3 p = cluster + glm::vec3(u(rng), u(rng), u(rng)) * (i % 97 == 0 ? 400.0f : 10.0f);
        const Aabb box{p, p + glm::vec3(0.2f + u(rng), 0.2f + u(rng), u(rng) < 0.5f ? 0.0f : 1.0f)};
        items.push_back(BvhItem{box, obbFromAabb(box), sphereAround(box), 1 + static_cast<uint32_t>(u(rng) * 40), i});
    }
    const SceneHierarchy one = buildItemBvh(items, ItemBvhOptions{.parallelMin = items.size() + 1});
    const SceneHierarchy two = buildItemBvh(items, ItemBvhOptions{.parallelMin = 1});
    expectEveryItemOnce(two, items);
    test::expectBitIdentical(one.bvh, two.bvh);
    EXPECT_EQ(one.leafDrawBegin, two.leafDrawBegin);
    EXPECT_EQ(one.leafDrawItems, two.leafDrawItems);
    EXPECT_LT(one.bvh.nodeCount(), 2 * items.size() - 1) << "some small items share leaves";
}

TEST(ItemBvh, NoItemsGivesAnEmptyRoot) {
    const SceneHierarchy sh = buildItemBvh({});
    ASSERT_EQ(sh.bvh.nodeCount(), 1u);
    EXPECT_EQ(sh.bvh.leafCount(), 1u);
    EXPECT_FALSE(sh.bvh.validate().has_value());
    EXPECT_EQ(sh.leafDrawBegin, (std::vector<uint32_t>{0, 0}));
}

}  // namespace
}  // namespace vfc
