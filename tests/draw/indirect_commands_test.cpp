#include "draw/indirect_commands.h"

#include <gtest/gtest.h>

#include <random>

#include "draw/leaf_draw_items.h"

namespace vfc {
namespace {

// A scene whose leaves draw the given items (no bounding volumes: command building never reads
// them). Materials: 0 untextured, 1 texture 0, 2 texture 1.
struct ItemScene {
    Scene scene;
    SceneHierarchy& h() { return scene.authored; }
};

ItemScene makeItemScene(const std::vector<std::vector<DrawItem>>& leaves) {
    ItemScene s;
    s.scene.materials.resize(3);
    s.scene.materials[1].texture = 0;
    s.scene.materials[2].texture = 1;
    s.scene.textures.resize(2);
    SceneHierarchy& h = s.h();
    h.leafDrawBegin.push_back(0);
    for (const auto& items : leaves) {
        for (const DrawItem& d : items) {
            h.leafDrawItems.push_back(static_cast<uint32_t>(s.scene.drawItems.size()));
            s.scene.drawItems.push_back(d);
        }
        h.leafDrawBegin.push_back(static_cast<uint32_t>(h.leafDrawItems.size()));
    }
    return s;
}

DrawItem mesh(uint32_t firstIndex, uint32_t material = 0, uint32_t transform = 0) {
    return DrawItem{firstIndex, 36, 0, material, transform};
}

struct Built {
    std::vector<IndirectCommand> commands;  // all chunks, baseInstance made absolute
    std::vector<uint32_t> instances;
    std::vector<std::vector<CommandBatch>> batches;  // per chunk
    CommandListTotals totals;
};

Built buildAll(const Scene& scene, const SceneHierarchy& h, const std::vector<LeafRange>& ranges, bool split,
               size_t chunk) {
    Built b;
    CommandListBuilder builder(scene, h, ranges, split);
    std::vector<IndirectCommand> commands(chunk);
    std::vector<uint32_t> instances(chunk);
    std::vector<CommandBatch> batches;
    while (!builder.done()) {
        const CommandListTotals t = builder.next(commands, instances, batches);
        EXPECT_GT(t.instances, 0u) << "a chunk of a list that is not done draws something";
        for (uint32_t c = 0; c < t.commands; ++c) {
            IndirectCommand cmd = commands[c];
            cmd.baseInstance += static_cast<uint32_t>(b.instances.size());
            b.commands.push_back(cmd);
        }
        b.instances.insert(b.instances.end(), instances.begin(), instances.begin() + t.instances);
        b.batches.push_back(batches);
        b.totals.commands += t.commands;
        b.totals.instances += t.instances;
        b.totals.triangles += t.triangles;
    }
    return b;
}

// What the per-leaf path draws: forEachLeafDrawItem's items, in its order.
std::vector<uint32_t> perLeafItems(const Scene& scene, const SceneHierarchy& h, const std::vector<LeafRange>& ranges) {
    std::vector<uint32_t> out;
    for (const LeafRange& r : ranges)
        forEachLeafDrawItem(scene, h, r.begin, r.end, [&](uint32_t, const DrawItem& d) {
            out.push_back(static_cast<uint32_t>(&d - scene.drawItems.data()));
        });
    return out;
}

// Expands the commands into the draw items they draw, instance by instance, checking that every
// instance's item has its command's mesh.
std::vector<uint32_t> drawnItems(const Scene& scene, const Built& b) {
    std::vector<uint32_t> out;
    for (const IndirectCommand& c : b.commands) {
        EXPECT_GE(c.instanceCount, 1u);
        for (uint32_t i = 0; i < c.instanceCount; ++i) {
            const uint32_t item = b.instances.at(c.baseInstance + i);
            const DrawItem& d = scene.drawItems[item];
            EXPECT_EQ(d.firstIndex, c.firstIndex);
            EXPECT_EQ(d.indexCount, c.count);
            EXPECT_EQ(static_cast<int32_t>(d.baseVertex), c.baseVertex);
            out.push_back(item);
        }
    }
    return out;
}

TEST(IndirectCommands, NeighboursSharingAMeshBecomeOneInstancedCommand) {
    // Leaves: [A] [A B] [A] [] [B B]: A A merge, B, A, then B B merge.
    ItemScene s = makeItemScene({{mesh(0)}, {mesh(0, 0, 1), mesh(36)}, {mesh(0)}, {}, {mesh(36), mesh(36, 0, 2)}});
    const Built b = buildAll(s.scene, s.h(), {{0, 5}}, true, 64);
    ASSERT_EQ(b.commands.size(), 4u);
    EXPECT_EQ(b.commands[0].instanceCount, 2u);
    EXPECT_EQ(b.commands[1].instanceCount, 1u);
    EXPECT_EQ(b.commands[2].instanceCount, 1u);
    EXPECT_EQ(b.commands[3].instanceCount, 2u);
    EXPECT_EQ(b.totals.instances, 6u);
    EXPECT_EQ(b.totals.triangles, 6u * 12u);
    EXPECT_EQ(drawnItems(s.scene, b), perLeafItems(s.scene, s.h(), {{0, 5}}));
    ASSERT_EQ(b.batches.size(), 1u);
    EXPECT_EQ(b.batches[0], (std::vector<CommandBatch>{{0, 4, -1}}));
}

TEST(IndirectCommands, BatchesSplitOnlyWhereTheTextureChanges) {
    // Textures: 0, none, 0, 1, none, 0: the untextured items join the batch they fall in.
    ItemScene s =
        makeItemScene({{mesh(0, 1)}, {mesh(36, 0)}, {mesh(72, 1)}, {mesh(108, 2)}, {mesh(144, 0)}, {mesh(180, 1)}});
    const Built split = buildAll(s.scene, s.h(), {{0, 6}}, true, 64);
    ASSERT_EQ(split.batches.size(), 1u);
    EXPECT_EQ(split.batches[0], (std::vector<CommandBatch>{{0, 3, 0}, {3, 2, 1}, {5, 1, 0}}));
    // A depth-only pass samples nothing: one batch.
    const Built whole = buildAll(s.scene, s.h(), {{0, 6}}, false, 64);
    EXPECT_EQ(whole.batches[0], (std::vector<CommandBatch>{{0, 6, -1}}));
}

TEST(IndirectCommands, EmptyRangesAndItemsWithoutIndicesDrawNothing) {
    ItemScene s = makeItemScene({{}, {DrawItem{0, 0, 0, 0, 0}}, {}});
    CommandListBuilder empty(s.scene, s.h(), {}, true);
    EXPECT_TRUE(empty.done());
    const std::vector<LeafRange> ranges{{0, 0}, {0, 3}, {3, 3}};
    const Built b = buildAll(s.scene, s.h(), ranges, true, 8);
    EXPECT_TRUE(b.commands.empty());
    EXPECT_EQ(drawItemCount(s.h(), ranges), 1u);  // an upper bound: the empty item counts
}

TEST(IndirectCommands, ChunkedListsDrawThePerLeafOrderForAnyChunkSize) {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 40; ++trial) {
        // Random leaves of 0-3 items over 4 meshes (neighbours often repeat one), 3 materials,
        // some items without indices; random visible ranges.
        std::vector<std::vector<DrawItem>> leaves(1 + rng() % 60);
        for (auto& items : leaves)
            for (uint32_t k = rng() % 4; k > 0; --k)
                items.push_back(DrawItem{static_cast<uint32_t>(36 * (rng() % 4)), rng() % 8 == 0 ? 0u : 36u, 0,
                                         static_cast<uint32_t>(rng() % 3), static_cast<uint32_t>(rng() % 5)});
        ItemScene s = makeItemScene(leaves);
        std::vector<LeafRange> ranges;
        for (uint32_t leaf = 0; leaf < leaves.size();) {
            const uint32_t end = std::min<uint32_t>(static_cast<uint32_t>(leaves.size()), leaf + 1 + rng() % 6);
            if (rng() % 2) ranges.push_back({leaf, end});
            leaf = end + rng() % 3;
        }
        const std::vector<uint32_t> expected = perLeafItems(s.scene, s.h(), ranges);
        for (size_t chunk : {size_t{1}, size_t{2}, size_t{3}, size_t{7}, size_t{1000}}) {
            SCOPED_TRACE("trial " + std::to_string(trial) + ", chunk " + std::to_string(chunk));
            for (bool split : {true, false}) {
                const Built b = buildAll(s.scene, s.h(), ranges, split, chunk);
                EXPECT_EQ(drawnItems(s.scene, b), expected);
                EXPECT_EQ(b.totals.instances, expected.size());
                uint32_t commandsInChunks = 0;
                for (const auto& batches : b.batches) {
                    // The batches of a chunk tile its commands in order, and each batch's textured
                    // items all sample its texture.
                    uint32_t next = 0;
                    for (const CommandBatch& batch : batches) {
                        EXPECT_EQ(batch.firstCommand, next);
                        EXPECT_GT(batch.commandCount, 0u);
                        next += batch.commandCount;
                    }
                    if (!split) {
                        EXPECT_LE(batches.size(), 1u);
                    }
                    commandsInChunks += next;
                }
                EXPECT_EQ(commandsInChunks, b.commands.size());
            }
        }
    }
}

TEST(IndirectCommands, EveryTexturedItemSamplesItsBatchTexture) {
    std::mt19937 rng(11);
    std::vector<std::vector<DrawItem>> leaves(200);
    for (auto& items : leaves)
        items.push_back(mesh(static_cast<uint32_t>(36 * (rng() % 3)), static_cast<uint32_t>(rng() % 3)));
    ItemScene s = makeItemScene(leaves);
    const std::vector<LeafRange> all{{0, 200}};  // the builder keeps a view of its ranges
    CommandListBuilder builder(s.scene, s.h(), all, true);
    std::vector<IndirectCommand> commands(50);
    std::vector<uint32_t> instances(50);
    std::vector<CommandBatch> batches;
    while (!builder.done()) {
        builder.next(commands, instances, batches);
        for (size_t i = 0; i < batches.size(); ++i) {
            if (i > 0) {
                EXPECT_NE(batches[i].texture, batches[i - 1].texture) << "a split with no texture change";
            }
            for (uint32_t c = batches[i].firstCommand; c < batches[i].firstCommand + batches[i].commandCount; ++c)
                for (uint32_t k = 0; k < commands[c].instanceCount; ++k) {
                    const int32_t t =
                        s.scene.materials[s.scene.drawItems[instances[commands[c].baseInstance + k]].material].texture;
                    if (t >= 0) {
                        EXPECT_EQ(t, batches[i].texture);
                    }
                }
        }
    }
}

}  // namespace
}  // namespace vfc
