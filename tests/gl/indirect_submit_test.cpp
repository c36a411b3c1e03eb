// The batched submission (docs/drawing.md) draws the same pixels and depths as one draw call per
// draw item, on the built-in scenes, a textured scene whose batches split at texture changes, a
// visible set spanning several stream-buffer chunks, leaves whose items change texture inside them, and with the cut-away clip plane; the depth
// pass of the occluders matches too. Refusals are tested GL-free (tests/draw).
#include <gtest/gtest.h>

#include "draw/draw_records.h"
#include "gl/depth_pass.h"
#include "gl/gl_context.h"
#include "gl/gl_loader.h"
#include "gl/item_id_render.h"
#include "gl/render_target.h"
#include "gl/renderer.h"
#include "render_helpers.h"
#include "scene/builtin_scenes.h"
#include "test_scene.h"
#include "vfc/cull/registry.h"
#include "vfc/math/frustum.h"

namespace vfc::test {
namespace {

constexpr int kWidth = 256, kHeight = 144;

class IndirectSubmit : public OsMesaTest {};

// Both submissions of one frame; fails unless their pixels are identical.
void expectSamePixels(const Scene& scene, const Viewpoint& vp, const std::string& culler, RenderedFrame& indirect,
                      int width = kWidth, int height = kHeight) {
    const RenderedFrame perLeaf = renderFrame(scene, vp.pose, vp.fovY, width, height, culler, SubmitMode::PerLeaf);
    indirect = renderFrame(scene, vp.pose, vp.fovY, width, height, culler, SubmitMode::Indirect);
    EXPECT_TRUE(perLeaf.image.rgba == indirect.image.rgba)
        << scene.name << ", viewpoint " << vp.name << ", " << culler << ": indirect and per-leaf pixels differ";
    EXPECT_EQ(perLeaf.triangles, indirect.triangles);
    EXPECT_EQ(perLeaf.commands, perLeaf.drawCalls) << "per-leaf: one command per call";
    EXPECT_LE(indirect.commands, perLeaf.commands);
}

TEST_F(IndirectSubmit, BuiltInScenesArePixelIdenticalToPerLeafInAFewCalls) {
    for (const char* name : {"factory", "cell", "shopfloor"}) {
        std::optional<Scene> scene{Scene{}};
        ASSERT_TRUE(makeBuiltinScene(name, kDefaultSceneSeed, *scene)) << name;
        for (size_t v = 0; v < std::min<size_t>(scene->viewpoints.size(), 2); ++v)
            for (const char* culler : {"none", "vfc-aabb:pc,mask,np"}) {
                RenderedFrame indirect;
                expectSamePixels(*scene, scene->viewpoints[v], culler, indirect);
                // Untextured scenes: one multi-draw call for the whole visible set.
                EXPECT_EQ(indirect.drawCalls, 1u) << name;
            }
    }
}

TEST_F(IndirectSubmit, TexturedBatchesSplitAtTextureChangesAndMatchPerLeaf) {
    const Scene scene = texturedCubeGrid();
    RenderedFrame indirect;
    expectSamePixels(scene, scene.viewpoints[0], "none", indirect);
    // The floor (checker) then runs of striped and checkered cubes: many batches, each one call,
    // fewer than the per-leaf calls.
    EXPECT_GT(indirect.drawCalls, 2u);
    EXPECT_LT(indirect.drawCalls, scene.drawItems.size());
    // Leaves of two items each, many changing texture inside the leaf: a batch splits inside a
    // leaf's items.
    Scene paired = texturedCubeGrid();
    paired.authored = pairedLeaves(paired.authored);
    RenderedFrame pairedIndirect;
    expectSamePixels(paired, paired.viewpoints[0], "none", pairedIndirect);
    EXPECT_EQ(pairedIndirect.drawCalls, indirect.drawCalls) << "the same texture runs, whatever the leaves";
}

TEST_F(IndirectSubmit, AVisibleSetSpanningSeveralChunksIsDrawnWhole) {
    // 70,200 cubes: two stream-buffer chunks of 65,536 items.
    const Scene scene = makeCubeGridScene(270, 260);
    Viewpoint vp = scene.viewpoints[0];
    vp.pose.position = {0.0, 300.0, 300.0};
    vp.pose.orientation = glm::quatLookAtRH(glm::normalize(glm::dvec3(0.0, -300.0, -300.0)), glm::dvec3(0, 1, 0));
    RenderedFrame indirect;
    expectSamePixels(scene, vp, "none", indirect, 96, 64);
    EXPECT_EQ(indirect.drawCalls, 2u);
    // The cubes share one mesh and neighbour each other in leaf order: instanced commands.
    EXPECT_LT(indirect.commands, 100u);
}

TEST_F(IndirectSubmit, TheCutAwayClipPlaneClipsBothAlike) {
    const Scene scene = makeCubeGridScene();
    const Viewpoint& vp = scene.viewpoints[0];
    const Projection projection = Projection::perspective(vp.fovY, double(kWidth) / kHeight, 0.1, 100.0);
    std::vector<Image> images;
    for (SubmitMode mode : {SubmitMode::PerLeaf, SubmitMode::Indirect}) {
        std::string error;
        RenderTarget target;
        ASSERT_TRUE(target.create(kWidth, kHeight, error)) << error;
        Renderer renderer;
        ASSERT_TRUE(renderer.init(scene, mode, error)) << error;
        EXPECT_EQ(renderer.submitMode(), mode);
        renderer.setClipPlane(glm::vec4(0.0f, -1.0f, 0.0f, 0.2f));
        VisibleSet all;
        all.addRange(0, scene.authored.bvh.leafCount());
        target.bind();
        DrawCounters counters;
        renderer.draw(scene.authored, all, vp.pose, projection, counters);
        images.push_back(readPixels(kWidth, kHeight));
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    }
    EXPECT_TRUE(images[0].rgba == images[1].rgba);
}

TEST_F(IndirectSubmit, TheOccludersDepthPassWritesTheSameDepths) {
    std::string error;
    std::optional<Scene> scene{Scene{}};
    ASSERT_TRUE(makeBuiltinScene("factory", kDefaultSceneSeed, *scene));
    const Viewpoint& vp = scene->viewpoints[0];
    const Projection projection = Projection::perspective(vp.fovY, double(kWidth) / kHeight, 0.1, vp.farDist);
    const glm::mat4 viewProjection{projection.matrix() * vp.pose.viewMatrix()};
    VisibleSet all;
    all.addRange(0, scene->authored.bvh.leafCount());
    std::vector<std::vector<float>> depths;
    for (SubmitMode mode : {SubmitMode::PerLeaf, SubmitMode::Indirect}) {
        SceneGpu gpu;
        ASSERT_TRUE(gpu.upload(*scene, mode, error)) << error;
        DepthPass pass;
        ASSERT_TRUE(pass.init(*scene, gpu, error)) << error;
        ASSERT_TRUE(pass.resize(kWidth, kHeight, error)) << error;
        DrawCounters counters;
        pass.draw(scene->authored, all, viewProjection, counters);
        EXPECT_EQ(counters.drawCalls, mode == SubmitMode::Indirect ? 1u : counters.commands);
        depths.emplace_back();
        pass.readDepth(depths.back());
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    }
    EXPECT_TRUE(depths[0] == depths[1]) << "the depth pass differs between submissions";
    size_t covered = 0;
    for (float d : depths[0]) covered += d < 1.0f;
    EXPECT_GT(covered, depths[0].size() / 2) << "the factory should cover most of the view";
}

// With item ids, the occluders' depth pass names the owner of every pixel: through either
// submission, the leaf of the draw item it records is, pixel for pixel, the leaf the item-id oracle
// finds there (both draw every leaf in the canonical order with the same depth test), and the depth
// is the one the pass writes without ids.
TEST_F(IndirectSubmit, TheOccludersDepthPassNamesEveryPixelsOwnerAsTheOracleDoes) {
    std::string error;
    std::optional<Scene> scene{Scene{}};
    ASSERT_TRUE(makeBuiltinScene("factory", kDefaultSceneSeed, *scene));
    const SceneHierarchy& h = scene->authored;
    const Viewpoint& vp = scene->viewpoints[0];
    const Projection projection = Projection::perspective(vp.fovY, double(kWidth) / kHeight, vp.nearDist, vp.farDist);
    const glm::mat4 viewProjection{projection.matrix() * vp.pose.viewMatrix()};
    std::vector<uint32_t> leafOfItem(scene->drawItems.size(), ~0u);
    for (uint32_t leaf = 0; leaf < h.bvh.leafCount(); ++leaf)
        for (uint32_t k = h.leafDrawBegin[leaf]; k < h.leafDrawBegin[leaf + 1]; ++k) leafOfItem[h.leafDrawItems[k]] = leaf;
    ItemIdRenderer oracle;
    ASSERT_TRUE(oracle.init(*scene, error)) << error;
    ItemIdFrame truth;
    ASSERT_TRUE(oracle.render(h, vp.pose, projection, kWidth, kHeight, truth, error)) << error;
    VisibleSet all;
    all.addRange(0, h.bvh.leafCount());
    for (SubmitMode mode : {SubmitMode::PerLeaf, SubmitMode::Indirect}) {
        SceneGpu gpu;
        ASSERT_TRUE(gpu.upload(*scene, mode, error)) << error;
        std::vector<float> depth[2];
        std::vector<uint32_t> ids;
        for (const DepthPassOutput output : {DepthPassOutput::DepthOnly, DepthPassOutput::DepthAndItemIds}) {
            DepthPass pass;
            ASSERT_TRUE(pass.init(*scene, gpu, error, output)) << error;
            ASSERT_TRUE(pass.resize(kWidth, kHeight, error)) << error;
            DrawCounters counters;
            pass.draw(h, all, viewProjection, counters);
            pass.readDepth(depth[output == DepthPassOutput::DepthAndItemIds]);
            pass.readItemIds(0, 0, kWidth - 1, kHeight - 1, ids);
            EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        }
        EXPECT_TRUE(depth[0] == depth[1]) << "recording ids changed the depth";
        {
            // The same ids from two passes (the first half of the leaves, then the rest drawn over
            // it, as hiz's second phase does), and a rectangle of them read alone.
            DepthPass pass;
            ASSERT_TRUE(pass.init(*scene, gpu, error, DepthPassOutput::DepthAndItemIds)) << error;
            ASSERT_TRUE(pass.resize(kWidth, kHeight, error)) << error;
            VisibleSet first, rest;
            first.addRange(0, h.bvh.leafCount() / 2);
            rest.addRange(h.bvh.leafCount() / 2, h.bvh.leafCount());
            DrawCounters counters;
            pass.draw(h, first, viewProjection, counters);
            pass.drawMore(h, rest, viewProjection, counters);
            std::vector<uint32_t> twoPasses, rect;
            pass.readItemIds(0, 0, kWidth - 1, kHeight - 1, twoPasses);
            EXPECT_TRUE(twoPasses == ids) << "drawn in two passes, the owners differ";
            const int x0 = 37, y0 = 21, x1 = 170, y1 = 99;
            pass.readItemIds(x0, y0, x1, y1, rect);
            size_t differing = 0;
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x)
                    differing += rect[static_cast<size_t>(y - y0) * (x1 - x0 + 1) + (x - x0)] !=
                                 ids[static_cast<size_t>(y) * kWidth + x];
            EXPECT_EQ(differing, 0u) << "a rectangle of ids read alone differs from the whole image's";
        }
        size_t owned = 0, mismatches = 0;
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                const uint32_t id = ids[static_cast<size_t>(y) * kWidth + x];  // rows bottom first
                const uint32_t expected = truth.ids[static_cast<size_t>(kHeight - 1 - y) * kWidth + x];  // top first
                const uint32_t leaf = id == 0 ? 0 : leafOfItem.at(id - 1) + 1;
                owned += id != 0;
                mismatches += leaf != expected;
            }
        EXPECT_EQ(mismatches, 0u) << (mode == SubmitMode::Indirect ? "indirect" : "per-leaf");
        EXPECT_GT(owned, ids.size() / 2) << "the factory should cover most of the view";
    }
}

}  // namespace
}  // namespace vfc::test
