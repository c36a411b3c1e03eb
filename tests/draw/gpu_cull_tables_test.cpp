// The static tables of GPU-driven culling: entries in exactly forEachLeafDrawItem's order, texture
// runs that split where CommandListBuilder splits batches over the whole scene, boxes that can
// never be culled marked, and the refusals of `--submit gpu`, all without a context.
#include "draw/gpu_cull_tables.h"
#include "draw/indirect_commands.h"
#include "draw/leaf_draw_items.h"
#include "draw/submit_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace vfc {
namespace {

// `leaves` random leaves of 0-3 draw items (some without indices) over materials 0 (untextured),
// 1 and 2 (textures 0 and 1); leaf l's box is [l, l + 1]^3, leaf 3's empty and leaf 5's NaN.
Scene randomLeafScene(uint32_t leaves, uint32_t seed) {
    std::mt19937 rng(seed);  // 32-bit results
    auto draw = [&rng](uint32_t n) { return static_cast<uint32_t>(rng() % n); };
    Scene s;
    s.materials.resize(3);
    s.materials[1].texture = 0;
    s.materials[2].texture = 1;
    s.textures.resize(2);
    SceneHierarchy& h = s.authored;
    h.leafDrawBegin.push_back(0);
    for (uint32_t l = 0; l < leaves; ++l) {
        const float f = static_cast<float>(l);
        Aabb box{glm::vec3(f), glm::vec3(f + 1.0f)};
        if (l == 3) box = Aabb{};
        if (l == 5) box.max.y = std::nanf("");
        h.bvh.aabb.push_back(box);
        h.bvh.leafNode.push_back(l);
        const uint32_t items = draw(4);
        for (uint32_t k = 0; k < items; ++k) {
            h.leafDrawItems.push_back(static_cast<uint32_t>(s.drawItems.size()));
            const uint32_t indices = draw(5) == 0 ? 0 : 3 * (1 + draw(4));
            s.drawItems.push_back(DrawItem{draw(100), indices, draw(7), draw(3), 0});
        }
        h.leafDrawBegin.push_back(static_cast<uint32_t>(h.leafDrawItems.size()));
    }
    return s;
}

TEST(GpuCullTables, EntriesFollowTheDrawOrderAndRunsSplitLikeBatches) {
    for (uint32_t seed = 1; seed <= 20; ++seed) {
        const Scene s = randomLeafScene(40, seed);
        const SceneHierarchy& h = s.authored;
        const GpuCullTables t = buildGpuCullTables(s, h, true);
        ASSERT_EQ(t.leafEntryBegin.size(), h.bvh.leafCount() + 1u);
        size_t e = 0;
        for (uint32_t leaf = 0; leaf < h.bvh.leafCount(); ++leaf) {
            EXPECT_EQ(t.leafEntryBegin[leaf], e);
            uint32_t triangles = 0;
            forEachLeafDrawItem(s, h, leaf, leaf + 1, [&](uint32_t, const DrawItem& d) {
                ASSERT_LT(e, t.entries.size());
                EXPECT_EQ(&s.drawItems[t.entries[e].drawItem], &d);
                EXPECT_EQ(t.entries[e].count, d.indexCount);
                EXPECT_EQ(t.entries[e].firstIndex, d.firstIndex);
                EXPECT_EQ(t.entries[e].baseVertex, static_cast<int32_t>(d.baseVertex));
                triangles += d.indexCount / 3;
                ++e;
            });
            EXPECT_EQ(t.leafTriangles[leaf], triangles);
        }
        EXPECT_EQ(t.entries.size(), e);
        // The whole scene through the CPU builder: its batches are the runs, item for item.
        const LeafRange all{0, h.bvh.leafCount()};
        CommandListBuilder builder(s, h, {&all, 1}, true);
        std::vector<IndirectCommand> commands(e + 1);
        std::vector<uint32_t> instances(e + 1);
        std::vector<CommandBatch> batches;
        (void)builder.next(commands, instances, batches);
        ASSERT_EQ(t.runs.size(), std::max<size_t>(batches.size(), 1)) << "seed " << seed;
        for (size_t r = 0; r < batches.size(); ++r) {
            uint32_t items = 0;
            for (uint32_t c = 0; c < batches[r].commandCount; ++c)
                items += commands[batches[r].firstCommand + c].instanceCount;
            EXPECT_EQ(t.runs[r].entryCount, items);
            EXPECT_EQ(t.runs[r].texture, batches[r].texture);
            EXPECT_EQ(t.runs[r].firstEntry, commands[batches[r].firstCommand].baseInstance);
            EXPECT_GE(t.runs[r].firstEntry, t.leafEntryBegin[t.runs[r].firstLeaf]);
            EXPECT_LT(t.runs[r].firstEntry, t.leafEntryBegin[t.runs[r].firstLeaf + 1]);
            for (uint32_t k = 0; k < items; ++k) EXPECT_EQ(t.entryRun[t.runs[r].firstEntry + k], r);
        }
    }
}

TEST(GpuCullTables, WithoutTexturesThereIsOneRunAndOnlyBadBoxesAreKept) {
    const Scene s = randomLeafScene(12, 7);
    const GpuCullTables t = buildGpuCullTables(s, s.authored, false);
    ASSERT_EQ(t.runs.size(), 1u);
    EXPECT_EQ(t.runs[0].texture, -1);
    EXPECT_EQ(t.runs[0].entryCount, t.entries.size());
    for (uint32_t leaf = 0; leaf < 12; ++leaf) {
        EXPECT_EQ(t.leafBoxes[leaf].min[3], leaf == 3 || leaf == 5 ? 1.0f : 0.0f) << leaf;
        if (leaf != 3) {
            EXPECT_EQ(t.leafBoxes[leaf].min[0], static_cast<float>(leaf));
        }
    }
}

IndirectSupport gpuGl45() { return IndirectSupport{4, 5, 16, int64_t{128} << 20, 16, 65535}; }

TEST(GpuCullTables, GpuModeIsTakenOnlyWhenAskedAndRefusedByName) {
    const Scene s = randomLeafScene(30, 3);
    std::string error;
    EXPECT_EQ(resolveSubmitMode(SubmitMode::Gpu, gpuGl45(), s, error), SubmitMode::Gpu);
    EXPECT_EQ(resolveSubmitMode(SubmitMode::Auto, gpuGl45(), s, error), SubmitMode::Indirect);
    EXPECT_TRUE(error.empty());
    EXPECT_EQ(parseSubmitMode("gpu"), SubmitMode::Gpu);
    EXPECT_EQ(submitModeChoices(), "auto|indirect|per-leaf|gpu");

    EXPECT_FALSE(resolveSubmitMode(SubmitMode::Gpu, IndirectSupport{3, 3}, s, error));
    EXPECT_EQ(error, "--submit gpu: needs GL 4.3 (multi-draw indirect, storage buffers); the context is GL 3.3");
    IndirectSupport few = gpuGl45();
    few.computeStorageBlocks = 6;
    EXPECT_FALSE(resolveSubmitMode(SubmitMode::Gpu, few, s, error));
    EXPECT_EQ(error, "--submit gpu: needs 7 storage buffers in a compute shader; the context allows 6");
    IndirectSupport groups = gpuGl45();
    groups.maxComputeGroupsX = 0;
    EXPECT_EQ(gpuRefusal(groups, s), "the scene's 30 leaves need 1 compute work groups in one dispatch; the context "
                                     "allows 0");
    IndirectSupport small = gpuGl45();
    small.maxStorageBlockBytes = 30 * 32 - 1;
    EXPECT_EQ(gpuRefusal(small, s), "the scene's 30 leaf boxes need 960 bytes of storage buffer; the context allows 959");
    small.maxStorageBlockBytes = 960;
    EXPECT_EQ(gpuRefusal(small, s), "");
    Scene manyItems = randomLeafScene(30, 3);
    manyItems.rebuilt.leafDrawItems.resize(100);  // the larger hierarchy sizes the buffers
    EXPECT_EQ(gpuRefusal(small, manyItems),
              "the scene's 100 indirect commands need 2000 bytes of storage buffer; the context allows 960");
    EXPECT_EQ(indirectRefusal(small, manyItems), "") << "the limits are gpu's own";
}

}  // namespace
}  // namespace vfc
