// The hierarchical test drops exactly the subtrees behind the pyramid: behind a wall the hidden
// box goes, the box in front of it and the one off the image stay, nothing outside the candidates
// is ever added, an empty pyramid hides nothing, and a leaf owning a pixel of the depth is never
// judged by it.
#include "occlusion/hierarchy_occlusion.h"

#include <gtest/gtest.h>

#include "occlusion/occluder_selection.h"
#include "occlusion/pixel_owners.h"
#include "scene/test_scene.h"
#include "vfc/math/camera_pose.h"

namespace vfc {
namespace {

constexpr int kWidth = 160, kHeight = 90;

struct WallView {
    Scene scene = test::makeOccludedBoxesScene();
    Projection projection;
    glm::dmat4 viewProjection{1.0};
    WallView() {
        const Viewpoint& vp = scene.viewpoints[0];
        projection = Projection::perspective(vp.fovY, double(kWidth) / kHeight, vp.nearDist, vp.farDist);
        viewProjection = glm::dmat4(glm::mat4(projection.matrix() * vp.pose.viewMatrix()));
    }
    // A full-screen wall at world z (the camera looks down -z from z = 5).
    [[nodiscard]] DepthPyramid wallAt(double z) const {
        const glm::dvec4 clip = viewProjection * glm::dvec4(0.0, 0.0, z, 1.0);
        const float depth = static_cast<float>(clip.z / clip.w * 0.5 + 0.5);
        std::vector<float> image(static_cast<size_t>(kWidth) * kHeight, depth);
        DepthPyramid p;
        p.build(image.data(), kWidth, kHeight);
        return p;
    }
    [[nodiscard]] uint32_t leafOf(uint32_t drawItem) const {
        const SceneHierarchy& h = scene.authored;
        for (uint32_t leaf = 0; leaf < h.bvh.leafCount(); ++leaf)
            if (h.leafDrawItems[h.leafDrawBegin[leaf]] == drawItem) return leaf;
        ADD_FAILURE() << "no leaf for draw item " << drawItem;
        return 0;
    }
    [[nodiscard]] VisibleSet allLeaves() const {
        VisibleSet all;
        all.addRange(0, scene.authored.bvh.leafCount());
        return all;
    }
};

TEST(HierarchyOcclusion, DropsTheBoxBehindAWallAndKeepsTheOthers) {
    const WallView v;
    const CullHierarchy& h = v.scene.authored.bvh;
    VisibleSet out;
    HierarchyOcclusionCounts counts;
    // Between the front box (z in [-1, 1]) and the hidden one (z in [-4.5, -3.5]).
    occludeHierarchy(h, v.allLeaves(), v.wallAt(-2.5), v.viewProjection, OcclusionTolerances{0.0f}, out, counts);
    const uint32_t hidden = v.leafOf(test::OccludedBoxes::hiddenDrawItem);
    EXPECT_FALSE(out.contains(hidden));
    EXPECT_TRUE(out.contains(v.leafOf(test::OccludedBoxes::frontDrawItem)));
    // Off the image, the third box covers no pixel: hidden without a depth test.
    EXPECT_FALSE(out.contains(v.leafOf(test::OccludedBoxes::offscreenDrawItem)));
    EXPECT_EQ(counts.nodesOccluded, 2u);
    EXPECT_EQ(counts.nodesTested, 4u);  // the root and its three leaves

    // A wall in front of everything hides the root: one test removes the whole scene, the
    // off-screen box with it.
    counts = {};
    occludeHierarchy(h, v.allLeaves(), v.wallAt(3.0), v.viewProjection, OcclusionTolerances{0.0f}, out, counts);
    EXPECT_TRUE(out.ranges().empty());
    EXPECT_EQ(counts.nodesTested, 1u);
    EXPECT_EQ(counts.nodesOccluded, 1u);
}

TEST(HierarchyOcclusion, NeverAddsALeafThatWasNotACandidate) {
    const WallView v;
    VisibleSet candidates;
    candidates.addLeaf(v.leafOf(test::OccludedBoxes::frontDrawItem));
    VisibleSet out;
    HierarchyOcclusionCounts counts;
    occludeHierarchy(v.scene.authored.bvh, candidates, v.wallAt(-90.0), v.viewProjection, OcclusionTolerances{0.0f}, out, counts);
    EXPECT_EQ(out, candidates);
}

TEST(HierarchyOcclusion, AnEmptyPyramidOrAWallWithinTheMarginHidesNothing) {
    const WallView v;
    VisibleSet out;
    HierarchyOcclusionCounts counts;
    occludeHierarchy(v.scene.authored.bvh, v.allLeaves(), DepthPyramid{}, v.viewProjection, OcclusionTolerances{0.0f}, out, counts);
    EXPECT_EQ(out, v.allLeaves());
    EXPECT_EQ(counts.nodesTested, 0u);
    // The hidden box's front face is at z = -3.5: a wall just in front of it hides it, but not
    // with a margin larger than the depth gap.
    occludeHierarchy(v.scene.authored.bvh, v.allLeaves(), v.wallAt(-3.4), v.viewProjection, OcclusionTolerances{0.0f}, out, counts);
    EXPECT_FALSE(out.contains(v.leafOf(test::OccludedBoxes::hiddenDrawItem)));
    occludeHierarchy(v.scene.authored.bvh, v.allLeaves(), v.wallAt(-3.4), v.viewProjection, OcclusionTolerances{0.01f}, out, counts);
    EXPECT_TRUE(out.contains(v.leafOf(test::OccludedBoxes::hiddenDrawItem)));
}

// A leaf that owns a pixel of the pyramid's depth is never judged by it: the wall in front of
// everything hides the root, unless a leaf below it is an owner; then the root is split untested,
// the owner kept untested, and its siblings still judged (and hidden).
TEST(HierarchyOcclusion, KeepsTheOwnersOfThePyramidsPixelsUntested) {
    const WallView v;
    const CullHierarchy& h = v.scene.authored.bvh;
    const uint32_t front = v.leafOf(test::OccludedBoxes::frontDrawItem);
    VisibleSet owners;
    owners.addLeaf(front);
    OcclusionTolerances t{0.0f};
    t.owners = &owners;
    VisibleSet out;
    HierarchyOcclusionCounts counts;
    occludeHierarchy(h, v.allLeaves(), v.wallAt(3.0), v.viewProjection, t, out, counts);
    VisibleSet expected;
    expected.addLeaf(front);
    EXPECT_EQ(out, expected);
    EXPECT_EQ(counts.nodesTested, 2u);  // the two other leaves; not the root, not the owner
    EXPECT_EQ(counts.nodesOccluded, 2u);
    // An owner that is no candidate is not added.
    VisibleSet candidates;
    candidates.addLeaf(v.leafOf(test::OccludedBoxes::hiddenDrawItem));
    occludeHierarchy(h, candidates, v.wallAt(3.0), v.viewProjection, t, out, counts);
    EXPECT_TRUE(out.ranges().empty());
}

TEST(PixelOwners, FindsEveryLeafThatDrawsAnItemSeenInSomePixel) {
    // Four leaves over draw items: leaf 0 {2}, leaf 1 {0, 3}, leaf 2 {}, leaf 3 {3, 1}. Item 3 is
    // drawn by two leaves: both own its pixels.
    SceneHierarchy h;
    h.bvh.leafNode.resize(4);  // only the leaf count is read
    h.leafDrawBegin = {0, 1, 3, 3, 5};
    h.leafDrawItems = {2, 0, 3, 3, 1};
    ASSERT_EQ(h.bvh.leafCount(), 4u);
    PixelOwners owners;
    owners.bind(h, 4);
    VisibleSet out;
    const std::vector<uint32_t> ids{0, 0, 3, 3, 0, 3, 9, 5};  // items 2 and 4 (id 5), and an id past the items
    owners.collect(ids, out);
    VisibleSet expected;
    expected.addLeaf(0);
    EXPECT_EQ(out, expected);
    owners.collect(std::vector<uint32_t>{4, 4, 1}, out);  // item 3 (two leaves), item 0 (leaf 1)
    expected.clear();
    expected.addRange(1, 2);
    expected.addLeaf(3);
    EXPECT_EQ(out, expected);
    owners.collect(std::vector<uint32_t>{0, 0}, out);  // nothing drawn: no owner, nothing left of the last call
    EXPECT_TRUE(out.ranges().empty());
    owners.collect(std::vector<uint32_t>{2}, out);  // item 1: leaf 3
    expected.clear();
    expected.addLeaf(3);
    EXPECT_EQ(out, expected);
    // A long image (the eight-pixel steps and the tail): runs of ids that change anywhere in a
    // step, against the owners counted one pixel at a time.
    std::vector<uint32_t> image(1003, 0);
    for (size_t i = 0; i < image.size(); ++i) image[i] = static_cast<uint32_t>((i / 13 + i / 7) % 3 == 0 ? 0 : (i % 29 < 20 ? 1 : 3));
    image[997] = 2;  // only in the tail: item 1, leaf 3
    image[0] = 4;    // only at the start: item 3, leaves 1 and 3
    owners.collect(image, out);
    expected.clear();
    expected.addRange(0, 2);  // id 3 (item 2, leaf 0) and id 1 (item 0, leaf 1)
    expected.addLeaf(3);
    EXPECT_EQ(out, expected);
    std::fill(image.begin(), image.end(), 1);
    image[515] = 3;  // one pixel inside a step
    owners.collect(image, out);
    expected.clear();
    expected.addRange(0, 2);
    EXPECT_EQ(out, expected);
    // Nothing bound: no id names an item.
    owners.forget();
    owners.collect(ids, out);
    EXPECT_TRUE(out.ranges().empty());
}

TEST(OccluderSelection, TakesTheLeavesCoveringTheMostPixels) {
    const WallView v;
    const CullHierarchy& h = v.scene.authored.bvh;
    const uint32_t front = v.leafOf(test::OccludedBoxes::frontDrawItem);
    const uint32_t hidden = v.leafOf(test::OccludedBoxes::hiddenDrawItem);
    VisibleSet one = largestOnScreen(h, v.allLeaves(), v.viewProjection, kWidth, kHeight, 1);
    EXPECT_EQ(one.leaves(), std::vector<uint32_t>{front});
    // The off-screen box covers no pixel: never chosen, however many are asked for.
    VisibleSet all = largestOnScreen(h, v.allLeaves(), v.viewProjection, kWidth, kHeight, 10);
    EXPECT_EQ(all.leaves(), (std::vector<uint32_t>{std::min(front, hidden), std::max(front, hidden)}));
    VisibleSet onlyHidden;
    onlyHidden.addLeaf(hidden);
    EXPECT_EQ(largestOnScreen(h, onlyHidden, v.viewProjection, kWidth, kHeight, 10), onlyHidden);
    EXPECT_TRUE(largestOnScreen(h, v.allLeaves(), v.viewProjection, kWidth, kHeight, 0).ranges().empty());
}

}  // namespace
}  // namespace vfc
