// A leaf whose box is not hidden whole is halved (hierarchy_occlusion.cpp): a long box seen along
// its length, behind occluders that come nearer towards its near end, goes only in pieces; and
// whatever the test hides, every point inside the box lies strictly behind the depth image at the
// pixel it projects to (random staircases of occluders with gaps, random boxes).
#include "occlusion/hierarchy_occlusion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "vfc/math/camera_pose.h"

namespace vfc {
namespace {

constexpr int kWidth = 320, kHeight = 180;

// One leaf, the root.
CullHierarchy oneLeaf(const Aabb& box) {
    CullHierarchy h;
    h.subtreeEnd = {1};
    h.parent = {-1};
    h.depth = {0};
    h.aabb = {box};
    h.leafBegin = {0};
    h.leafEnd = {1};
    h.leafNode = {0};
    return h;
}

// The camera at the origin looking down -z.
struct StreetView {
    Projection projection = Projection::perspective(1.0, double(kWidth) / kHeight, 0.1, 100.0);
    glm::dmat4 viewProjection = glm::dmat4(glm::mat4(projection.matrix()));

    [[nodiscard]] float windowDepth(double distance) const {
        const glm::dvec4 clip = viewProjection * glm::dvec4(0.0, 0.0, -distance, 1.0);
        return static_cast<float>(clip.z / clip.w * 0.5 + 0.5);
    }
    // x / distance of what column `px`'s centre sees.
    [[nodiscard]] double slopeOfColumn(int px) const {
        const double ndc = (px + 0.5) / kWidth * 2.0 - 1.0;
        return ndc / viewProjection[0][0];
    }
    // Occluders to the right of the axis, each column's at distance `nearness / slope`: nearer
    // the further out it looks, as the facades of a street seen from its middle.
    [[nodiscard]] std::vector<float> staircase(double nearness) const {
        std::vector<float> image(static_cast<size_t>(kWidth) * kHeight, 1.0f);
        for (int x = 0; x < kWidth; ++x) {
            const double slope = slopeOfColumn(x);
            const float d = slope <= 0.0 ? 1.0f : windowDepth(std::max(nearness / slope, 0.11));
            for (int y = 0; y < kHeight; ++y) image[static_cast<size_t>(y) * kWidth + x] = d;
        }
        return image;
    }
};

bool leafHidden(const Aabb& box, const DepthPyramid& pyramid, const glm::dmat4& viewProjection,
                HierarchyOcclusionCounts& counts) {
    const CullHierarchy h = oneLeaf(box);
    VisibleSet all, out;
    all.addLeaf(0);
    occludeHierarchy(h, all, pyramid, viewProjection, 0.0f, out, counts);
    return out.ranges().empty();
}

TEST(LeafPieces, ALongBoxSeenAlongItsLengthIsHiddenInPieces) {
    const StreetView v;
    // x in [0.9, 1.1], z from -2 to -20: its near end projects far right, its far end near the
    // centre, where the occluders are far away (but still in front of the box's far end).
    const Aabb box{{0.9f, -0.1f, -20.0f}, {1.1f, 0.1f, -2.0f}};
    const std::vector<float> image = v.staircase(0.5);
    DepthPyramid pyramid;
    pyramid.build(image.data(), kWidth, kHeight);
    HierarchyOcclusionCounts counts;
    EXPECT_TRUE(leafHidden(box, pyramid, v.viewProjection, counts));
    EXPECT_EQ(counts.nodesTested, 1u);
    EXPECT_EQ(counts.nodesOccluded, 1u);
    // Not hidden whole: the box's nearest depth is in front of the occluders at its far end.
    EXPECT_GE(counts.piecesTested, 2u);

    // Occluders that fall behind the box's far end somewhere: it stays.
    const std::vector<float> behind = v.staircase(1.2);
    pyramid.build(behind.data(), kWidth, kHeight);
    counts = {};
    EXPECT_FALSE(leafHidden(box, pyramid, v.viewProjection, counts));
}

TEST(LeafPieces, WhatItHidesLiesBehindTheDepthAtEveryPixel) {
    const StreetView v;
    std::mt19937 rng(20261221);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int hidden = 0, hiddenOnlyInPieces = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        std::vector<float> image = v.staircase(0.3 + 0.5 * unit(rng));
        // Gaps between the facades, open to the far plane: a test that skipped part of a box
        // would hide one that shows through a gap.
        for (int gap = static_cast<int>(4 * unit(rng)); gap > 0; --gap) {
            const int x0 = static_cast<int>(kWidth * unit(rng)), width = 1 + static_cast<int>(6 * unit(rng));
            for (int x = x0; x < std::min(x0 + width, kWidth); ++x)
                for (int y = 0; y < kHeight; ++y) image[static_cast<size_t>(y) * kWidth + x] = 1.0f;
        }
        DepthPyramid pyramid;
        pyramid.build(image.data(), kWidth, kHeight);
        const float x0 = static_cast<float>(0.2 + 1.5 * unit(rng)), y0 = static_cast<float>(-1.0 + 2.0 * unit(rng));
        const float z0 = static_cast<float>(-1.0 - 10.0 * unit(rng));
        const Aabb box{{x0, y0, z0 - static_cast<float>(20.0 * unit(rng))},
                       {x0 + static_cast<float>(0.5 * unit(rng)), y0 + static_cast<float>(0.5 * unit(rng)), z0}};
        HierarchyOcclusionCounts counts;
        if (!leafHidden(box, pyramid, v.viewProjection, counts)) continue;
        ++hidden;
        if (counts.piecesTested > 0) ++hiddenOnlyInPieces;
        // Every point of a 17^3 grid over the box: strictly behind the image where it lands.
        constexpr int kSteps = 16;
        for (int i = 0; i <= kSteps; ++i)
            for (int j = 0; j <= kSteps; ++j)
                for (int k = 0; k <= kSteps; ++k) {
                    const glm::dvec3 t{double(i) / kSteps, double(j) / kSteps, double(k) / kSteps};
                    const glm::dvec3 p = glm::dvec3(box.min) + t * (glm::dvec3(box.max) - glm::dvec3(box.min));
                    const glm::dvec4 clip = v.viewProjection * glm::dvec4(p, 1.0);
                    const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
                    const int px = static_cast<int>(std::floor((ndc.x + 1.0) * 0.5 * kWidth));
                    const int py = static_cast<int>(std::floor((ndc.y + 1.0) * 0.5 * kHeight));
                    if (px < 0 || py < 0 || px >= kWidth || py >= kHeight || std::abs(ndc.z) > 1.0) continue;
                    const double depth = ndc.z * 0.5 + 0.5;
                    ASSERT_GT(depth, image[static_cast<size_t>(py) * kWidth + px])
                        << "trial " << trial << ": a hidden box's point at pixel " << px << "," << py;
                }
    }
    // The test must have hidden boxes, and some of them only piece by piece, to mean anything.
    EXPECT_GE(hidden, 100);
    EXPECT_GE(hiddenOnlyInPieces, 20);
}

}  // namespace
}  // namespace vfc
