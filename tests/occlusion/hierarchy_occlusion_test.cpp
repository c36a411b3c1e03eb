// The hierarchical test drops exactly the subtrees behind the pyramid: behind a wall the hidden
// box goes, the box in front of it and the one off the image stay, nothing outside the candidates
// is ever added, and an empty pyramid hides nothing.
#include "occlusion/hierarchy_occlusion.h"

#include <gtest/gtest.h>

#include "occlusion/occluder_selection.h"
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
