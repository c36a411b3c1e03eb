// The per-texel test (hierarchy_occlusion.cpp, box_depth_bound.h): the depth of a box's front faces
// over a pixel rectangle is a lower bound of the depth of every point of the box seen there; a long
// box seen along its length, behind occluders that come nearer towards its near end, is hidden
// texel by texel where its nearest depth cannot hide it; and whatever the test hides, every point
// inside the box lies strictly behind the depth image at the pixel it projects to (random
// staircases of occluders with gaps, random boxes). And the pyramid's recursion answers as a
// pixel-by-pixel comparison does.
#include "occlusion/box_depth_bound.h"
#include "occlusion/depth_pyramid.h"
#include "occlusion/hierarchy_occlusion.h"
#include "occlusion/screen_box.h"

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include <algorithm>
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

// The centre and 8 points one sample spread away from it, in units of the spread.
constexpr double kDiagonal = 0.70710678118654752;
const glm::dvec2 kSpreadOffsets[] = {{0, 0},  {1, 0}, {-1, 0}, {0, 1}, {0, -1}, {kDiagonal, kDiagonal}, {kDiagonal, -kDiagonal},
                                     {-kDiagonal, kDiagonal}, {-kDiagonal, -kDiagonal}};

bool leafHidden(const Aabb& box, const DepthPyramid& pyramid, const glm::dmat4& viewProjection,
                HierarchyOcclusionCounts& counts, double sampleSpread = kWorstSampleSpread) {
    const CullHierarchy h = oneLeaf(box);
    VisibleSet all, out;
    all.addLeaf(0);
    occludeHierarchy(h, all, pyramid, viewProjection, OcclusionTolerances{0.0f, sampleSpread}, out, counts);
    return out.ranges().empty();
}

// The window depth where the ray through window position (x, y) enters `box`, or -1 where it
// misses: the slab method, in world space, in double.
double entryDepth(const Aabb& box, const glm::dmat4& viewProjection, double x, double y) {
    const glm::dmat4 inverse = glm::inverse(viewProjection);
    const double nx = 2.0 * x / kWidth - 1.0, ny = 2.0 * y / kHeight - 1.0;
    const glm::dvec4 a = inverse * glm::dvec4(nx, ny, -1.0, 1.0), b = inverse * glm::dvec4(nx, ny, 1.0, 1.0);
    const glm::dvec3 from = glm::dvec3(a) / a.w, dir = glm::dvec3(b) / b.w - from;
    double t0 = 0.0, t1 = 1.0;
    for (int k = 0; k < 3; ++k) {
        if (std::abs(dir[k]) < 1e-300) {
            if (from[k] < box.min[k] || from[k] > box.max[k]) return -1.0;
            continue;
        }
        double ta = (box.min[k] - from[k]) / dir[k], tb = (box.max[k] - from[k]) / dir[k];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
    }
    if (t0 > t1) return -1.0;
    const glm::dvec4 clip = viewProjection * glm::dvec4(from + t0 * dir, 1.0);
    return clip.z / clip.w * 0.5 + 0.5;
}

TEST(BoxDepthBound, BoundsFromBelowTheDepthOfEveryRayThatMeetsTheBox) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int rays = 0, tighter = 0;
    for (int trial = 0; trial < 400; ++trial) {
        CameraPose pose;
        pose.position = {20.0 * u(rng) - 10.0, 20.0 * u(rng) - 10.0, 20.0 * u(rng) - 10.0};
        pose.orientation = glm::normalize(glm::dquat(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5));
        const Projection p = Projection::perspective(0.3 + 1.5 * u(rng), double(kWidth) / kHeight, 0.1, 300.0);
        const glm::dmat4 vp = glm::dmat4(glm::mat4(p.matrix() * pose.viewMatrix()));
        const DepthBoundView view = DepthBoundView::of(vp, kWidth, kHeight);
        ASSERT_NEAR(glm::distance(view.eye, pose.position), 0.0, 1e-3);
        for (int b = 0; b < 20; ++b) {
            const glm::vec3 lo{float(40 * u(rng) - 20), float(40 * u(rng) - 20), float(40 * u(rng) - 20)};
            const Aabb box{lo, lo + glm::vec3(float(8 * u(rng)), float(8 * u(rng)), float(8 * u(rng)))};
            const ScreenBox s = projectBox(box, vp, kWidth, kHeight);
            if (!s.bounded) continue;
            const Aabb grown = grownForRounding(box);
            const BoxDepthBound bound(grown, view, kWorstSampleSpread);
            for (int r = 0; r < 20; ++r) {
                // A random sub-rectangle of the box's rectangle, and a random sample point in it
                // (its pixels' centres, spread by up to kWorstSampleSpread).
                const int x0 = s.x0 + int(u(rng) * (s.x1 - s.x0 + 1)), y0 = s.y0 + int(u(rng) * (s.y1 - s.y0 + 1));
                const int x1 = std::min(s.x1, x0 + int(u(rng) * 6)), y1 = std::min(s.y1, y0 + int(u(rng) * 6));
                const double lower = bound.lowerBound(x0, y0, x1, y1);
                for (int k = 0; k < 8; ++k) {
                    const double x = x0 + 0.5 - kWorstSampleSpread + u(rng) * (x1 - x0 + 2 * kWorstSampleSpread);
                    const double y = y0 + 0.5 - kWorstSampleSpread + u(rng) * (y1 - y0 + 2 * kWorstSampleSpread);
                    const double depth = entryDepth(box, vp, x, y);
                    if (depth < 0.0) continue;
                    ++rays;
                    ASSERT_LE(lower, depth + 1e-12) << "trial " << trial << ": pixels " << x0 << ".." << x1 << " x "
                                                    << y0 << ".." << y1 << ", ray at " << x << "," << y;
                    if (lower > s.nearDepth + 1e-6) ++tighter;
                }
            }
        }
    }
    EXPECT_GT(rays, 10000);
    EXPECT_GT(tighter, rays / 10);  // the faces' bound is often above the nearest corner's
}

TEST(TexelTest, ALongBoxSeenAlongItsLengthIsHiddenTexelByTexel) {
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
    EXPECT_GE(counts.texelsTested, 2u);

    // Occluders that fall behind the box's far end somewhere: it stays.
    const std::vector<float> behind = v.staircase(1.2);
    pyramid.build(behind.data(), kWidth, kHeight);
    counts = {};
    EXPECT_FALSE(leafHidden(box, pyramid, v.viewProjection, counts));
}

class TexelTestSpread : public testing::TestWithParam<double> {};

TEST_P(TexelTestSpread, WhatItHidesLiesBehindTheDepthAtEveryPixel) {
    const double spread = GetParam();
    const StreetView v;
    std::mt19937 rng(20261221);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int hidden = 0, hiddenOnlyTexelByTexel = 0;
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
        if (!leafHidden(box, pyramid, v.viewProjection, counts, spread)) continue;
        ++hidden;
        if (counts.texelsTested > 0) ++hiddenOnlyTexelByTexel;
        // Every pixel a ray through a sample point near its centre (the spread off at most) enters
        // the box at: the box is strictly behind the image there. The pixels are those of the
        // projected corners' bounding rectangle, grown by a pixel.
        double minX = kWidth, maxX = 0, minY = kHeight, maxY = 0;
        for (int c = 0; c < 8; ++c) {
            const glm::dvec4 clip = v.viewProjection * glm::dvec4(c & 1 ? box.max.x : box.min.x,
                                                                  c & 2 ? box.max.y : box.min.y,
                                                                  c & 4 ? box.max.z : box.min.z, 1.0);
            minX = std::min(minX, (clip.x / clip.w + 1.0) * 0.5 * kWidth);
            maxX = std::max(maxX, (clip.x / clip.w + 1.0) * 0.5 * kWidth);
            minY = std::min(minY, (clip.y / clip.w + 1.0) * 0.5 * kHeight);
            maxY = std::max(maxY, (clip.y / clip.w + 1.0) * 0.5 * kHeight);
        }
        for (int py = std::max(0, int(minY) - 1); py <= std::min(kHeight - 1, int(maxY) + 1); ++py)
            for (int px = std::max(0, int(minX) - 1); px <= std::min(kWidth - 1, int(maxX) + 1); ++px)
                for (const glm::dvec2 offset : kSpreadOffsets) {
                    const glm::dvec2 at = glm::dvec2(px + 0.5, py + 0.5) + spread * offset;
                    const double depth = entryDepth(box, v.viewProjection, at.x, at.y);
                    if (depth < 0.0) continue;
                    ASSERT_GT(depth, image[static_cast<size_t>(py) * kWidth + px])
                        << "trial " << trial << ": a hidden box covers pixel " << px << "," << py;
                }
    }
    // The test must have hidden boxes, and some of them only texel by texel, to mean anything.
    EXPECT_GE(hidden, 100);
    EXPECT_GE(hiddenOnlyTexelByTexel, 20);
}

// The GL's least sub-pixel precision, and llvmpipe's.
INSTANTIATE_TEST_SUITE_P(SubpixelBits, TexelTestSpread, testing::Values(kWorstSampleSpread, sampleSpreadFor(8)));

TEST(TexelTest, ThePyramidsRecursionAnswersAsPixelByPixel) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> d(0.0f, 1.0f);
    for (const auto& [w, h] : {std::pair{7, 5}, {64, 64}, {161, 93}}) {
        std::vector<float> depth(static_cast<size_t>(w) * static_cast<size_t>(h));
        // Smooth with a few dips, so that some rectangles pass and some fail.
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) depth[size_t(y) * w + x] = 0.5f + 0.4f * std::sin(0.3f * x) * std::cos(0.2f * y);
        for (int k = 0; k < 5; ++k) depth[size_t(rng() % h) * w + rng() % w] = 0.05f;
        DepthPyramid pyramid;
        pyramid.build(depth.data(), w, h);
        int passed = 0, failed = 0;
        for (int trial = 0; trial < 400; ++trial) {
            const int x0 = int(rng() % w), y0 = int(rng() % h);
            const int x1 = std::min(w - 1, x0 + int(rng() % 40)), y1 = std::min(h - 1, y0 + int(rng() % 40));
            // A bound that rises to the right: its minimum over a rectangle is at its left edge.
            const float base = d(rng), slope = 0.02f * d(rng);
            auto bound = [&](int bx0, int, int, int) { return base + slope * float(bx0); };
            bool expected = true;
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x)
                    if (!(bound(x, y, x, y) > depth[size_t(y) * w + x])) expected = false;
            const bool got = pyramid.behindEverywhere(x0, y0, x1, y1, 4, 0.0f, bound,
                                                      [](int, int, int, int) { return true; }, 1 << 20);
            ASSERT_EQ(got, expected) << w << "x" << h << " trial " << trial;
            (got ? passed : failed)++;
            // Out of budget: unproven.
            if (expected && (x1 > x0 || y1 > y0)) {
                EXPECT_FALSE(pyramid.behindEverywhere(x0, y0, x1, y1, 1, 0.0f, bound,
                                                      [](int, int, int, int) { return true; }, 0));
            }
        }
        EXPECT_GT(passed, 10);
        EXPECT_GT(failed, 10);
    }
}

}  // namespace
}  // namespace vfc
