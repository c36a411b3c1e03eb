// The item-id oracle (the ground truth for occlusion culling) finds exactly the leaves that own a
// pixel: hidden and off-screen leaves are absent, every frustum culler keeps all it finds, and its
// coverage is the colour render's coverage pixel for pixel.
#include "gl/gl_context.h"
#include "gl/item_id_render.h"
#include "gl/readback.h"
#include "gl/renderer.h"
#include "scene/builtin_scenes.h"
#include "test_scene.h"
#include "vfc/cull/registry.h"
#include "vfc/math/frustum.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

namespace vfc::test {
namespace {

constexpr int kWidth = 320, kHeight = 180;

Projection projectionFor(const Viewpoint& vp) {
    return Projection::perspective(vp.fovY, double(kWidth) / kHeight, vp.nearDist, vp.farDist);
}

ItemIdFrame oracle(const Scene& scene, const Viewpoint& vp) {
    std::string error;
    ItemIdRenderer ids;
    EXPECT_TRUE(ids.init(scene, error)) << error;
    ItemIdFrame frame;
    EXPECT_TRUE(ids.render(scene.authored, vp.pose, projectionFor(vp), kWidth, kHeight, frame, error)) << error;
    return frame;
}

uint32_t leafOfDrawItem(const SceneHierarchy& h, uint32_t item) {
    for (uint32_t leaf = 0; leaf < h.bvh.leafCount(); ++leaf)
        for (uint32_t k = h.leafDrawBegin[leaf]; k < h.leafDrawBegin[leaf + 1]; ++k)
            if (h.leafDrawItems[k] == item) return leaf;
    ADD_FAILURE() << "no leaf draws item " << item;
    return 0;
}

TEST(ItemIdOracle, FindsOnlyTheFrontBoxOfOccludedBoxes) {
    std::string error;
    auto ctx = createHeadlessContext(HeadlessBackend::OsMesa, error);
    ASSERT_TRUE(ctx) << error;
    const Scene scene = makeOccludedBoxesScene();
    const ItemIdFrame f = oracle(scene, scene.viewpoints[0]);
    const uint32_t front = leafOfDrawItem(scene.authored, OccludedBoxes::frontDrawItem);
    EXPECT_EQ(f.visibleLeaves, std::vector<uint32_t>{front});
    ASSERT_EQ(f.pixelCount.size(), 3u);
    uint64_t covered = 0;
    for (const uint32_t id : f.ids) covered += id != 0;
    EXPECT_EQ(f.pixelCount[front], covered);
    EXPECT_GT(covered, 0u);
    EXPECT_LT(covered, f.ids.size());  // the box does not fill the view: background remains
}

TEST(ItemIdOracle, FrustumCullersKeepEveryOracleLeafOfTheFactory) {
    std::string error;
    auto ctx = createHeadlessContext(HeadlessBackend::OsMesa, error);
    ASSERT_TRUE(ctx) << error;
    Scene scene;
    ASSERT_TRUE(makeBuiltinScene("factory", kDefaultSceneSeed, scene));
    const Viewpoint& vp = scene.viewpoints[0];
    const ItemIdFrame f = oracle(scene, vp);
    ASSERT_FALSE(f.visibleLeaves.empty());
    const SceneHierarchy& h = scene.authored;
    Frustum frustum;
    const auto frustumError = makeFrustum(vp.pose, projectionFor(vp), h.bvh.coordinateBound, frustum);
    ASSERT_FALSE(frustumError) << *frustumError;
    uint64_t fewestFrustumVisible = h.bvh.leafCount();
    for (const std::string& spec : allCullerConfigs()) {
        auto culler = createCuller(spec, error);
        ASSERT_TRUE(culler) << error;
        culler->bind(h.bvh);
        VisibleSet visible;
        culler->cull(frustum, visible, nullptr);
        for (const uint32_t leaf : f.visibleLeaves)
            EXPECT_TRUE(visible.contains(leaf)) << spec << " culls leaf " << leaf;
        fewestFrustumVisible = std::min(fewestFrustumVisible, visible.leafCount());
    }
    // Walls and shelves hide most of what the frustum holds.
    std::cout << "factory viewpoint 0 at " << kWidth << "x" << kHeight << ": " << f.visibleLeaves.size()
              << " oracle-visible leaves, " << fewestFrustumVisible << " frustum-visible (fewest of "
              << allCullerConfigs().size() << " cullers), " << h.bvh.leafCount() << " leaves\n";
    RecordProperty("oracle_visible", static_cast<int>(f.visibleLeaves.size()));
    RecordProperty("frustum_visible", static_cast<int>(fewestFrustumVisible));
    EXPECT_LT(f.visibleLeaves.size(), fewestFrustumVisible);
}

Image colourFrame(const Scene& scene, const Viewpoint& vp, const VisibleSet& visible) {
    std::string error;
    RenderTarget target;
    EXPECT_TRUE(target.create(kWidth, kHeight, error)) << error;
    Renderer renderer;
    EXPECT_TRUE(renderer.init(scene, SubmitMode::Auto, error)) << error;
    target.bind();
    DrawCounters counters;
    renderer.draw(scene.authored, visible, vp.pose, projectionFor(vp), counters);
    return readPixels(kWidth, kHeight);
}

// The oracle's background is the colour render's background, pixel for pixel, and drawing only the
// oracle's leaves gives the colour render of all leaves byte for byte: the two passes rasterize
// alike, so a leaf without an id pixel contributes nothing to the frame.
void expectSameCoverage(const Scene& scene, const Viewpoint& vp, bool expectBackground) {
    const ItemIdFrame f = oracle(scene, vp);
    VisibleSet all;
    all.addRange(0, scene.authored.bvh.leafCount());
    const Image img = colourFrame(scene, vp, all);
    ASSERT_EQ(img.rgba.size(), f.ids.size() * 4);
    // Renderer::draw's clear colour (0.62, 0.68, 0.75) as RGBA8.
    const uint8_t clear[3] = {158, 173, 191};
    uint64_t mismatches = 0, background = 0;
    for (size_t i = 0; i < f.ids.size(); ++i) {
        const bool colourBackground =
            img.rgba[4 * i] == clear[0] && img.rgba[4 * i + 1] == clear[1] && img.rgba[4 * i + 2] == clear[2];
        mismatches += colourBackground != (f.ids[i] == 0);
        background += f.ids[i] == 0;
    }
    EXPECT_EQ(mismatches, 0u) << scene.name << ": of " << f.ids.size() << " pixels, " << background << " background";
    if (expectBackground) {
        EXPECT_GT(background, 0u) << scene.name;  // both kinds of pixel, so the check means something
        EXPECT_LT(background, f.ids.size()) << scene.name;
    }
    VisibleSet oracleLeaves;
    for (const uint32_t leaf : f.visibleLeaves) oracleLeaves.addLeaf(leaf);
    EXPECT_TRUE(colourFrame(scene, vp, oracleLeaves).rgba == img.rgba)
        << scene.name << ": drawing only the oracle's " << f.visibleLeaves.size() << " leaves changed pixels";
}

TEST(ItemIdOracle, CoversExactlyThePixelsTheRendererDraws) {
    std::string error;
    auto ctx = createHeadlessContext(HeadlessBackend::OsMesa, error);
    ASSERT_TRUE(ctx) << error;
    const Scene grid = makeCubeGridScene();
    expectSameCoverage(grid, grid.viewpoints[0], true);
    const Scene boxes = makeOccludedBoxesScene();
    expectSameCoverage(boxes, boxes.viewpoints[0], true);
    // Inside the hall every pixel is covered; the byte-for-byte check is the one that bites here.
    Scene factory;
    ASSERT_TRUE(makeBuiltinScene("factory", kDefaultSceneSeed, factory));
    expectSameCoverage(factory, factory.viewpoints[0], false);
}

}  // namespace
}  // namespace vfc::test
