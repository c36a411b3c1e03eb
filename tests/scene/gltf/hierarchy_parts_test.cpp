// The pieces of the rebuilt hierarchy on their own: triangle chunking and the item BVH.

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

TEST(ItemBvh, OneLeafPerItemAndValid) {
    std::vector<BvhItem> items;
    for (uint32_t i = 0; i < 37; ++i) {
        const glm::vec3 p(float(i % 7) * 3.0f, float(i / 7) * 2.0f, 0.0f);
        Aabb box{p, p + glm::vec3(1.0f)};
        items.push_back(BvhItem{box, obbFromAabb(box), sphereAround(box), i + 1, i});
    }
    const CullHierarchy h = buildItemBvh(items);
    ASSERT_FALSE(h.validate().has_value()) << *h.validate();
    ASSERT_EQ(h.leafCount(), items.size());
    std::vector<uint32_t> payloads;
    for (uint32_t l = 0; l < h.leafCount(); ++l) {
        const uint32_t item = h.nodePayload[h.leafNode[l]];
        payloads.push_back(item);
        EXPECT_EQ(h.leafTriangles[l], item + 1);
    }
    std::sort(payloads.begin(), payloads.end());
    for (uint32_t i = 0; i < payloads.size(); ++i) EXPECT_EQ(payloads[i], i);
    EXPECT_LE(h.maxDepth, 12) << "SAH splits of a grid stay shallow";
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
            items.push_back(BvhItem{box, obbFromAabb(box), sphereAround(box), 1, i});
        }
        const CullHierarchy h = buildItemBvh(items);
        ASSERT_EQ(h.leafCount(), count);
        EXPECT_EQ(h.nodeCount(), 2 * count - 1);
    }
}

TEST(ItemBvh, NoItemsGivesAnEmptyRoot) {
    const CullHierarchy h = buildItemBvh({});
    ASSERT_EQ(h.nodeCount(), 1u);
    EXPECT_EQ(h.leafCount(), 1u);
    EXPECT_FALSE(h.validate().has_value());
}

}  // namespace
}  // namespace vfc
