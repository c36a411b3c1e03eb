// The max-depth pyramid bounds every rectangle's depths from above (never below: a bound below
// the true maximum would hide visible geometry), and is tight for single pixels at level 0.
#include "occlusion/depth_pyramid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace vfc {
namespace {

std::vector<float> randomDepth(int width, int height, std::mt19937& rng) {
    std::uniform_real_distribution<float> d(0.0f, 1.0f);
    std::vector<float> depth(static_cast<size_t>(width) * static_cast<size_t>(height));
    for (float& v : depth) v = d(rng);
    return depth;
}

float bruteMax(const std::vector<float>& depth, int width, int x0, int y0, int x1, int y1) {
    float m = 0.0f;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) m = std::max(m, depth[static_cast<size_t>(y) * width + x]);
    return m;
}

TEST(DepthPyramid, BoundsEveryRectangleFromAboveOnOddSizes) {
    std::mt19937 rng(7);
    for (const auto& [w, h] : {std::pair{1, 1}, {2, 1}, {7, 5}, {33, 17}, {160, 90}, {257, 129}}) {
        const auto depth = randomDepth(w, h, rng);
        DepthPyramid p;
        p.build(depth.data(), w, h);
        EXPECT_EQ(p.maxDepth(0, 0, w - 1, h - 1), *std::max_element(depth.begin(), depth.end())) << w << "x" << h;
        std::uniform_int_distribution<int> px(0, w - 1), py(0, h - 1);
        for (int i = 0; i < 2000; ++i) {
            int x0 = px(rng), x1 = px(rng), y0 = py(rng), y1 = py(rng);
            if (x0 > x1) std::swap(x0, x1);
            if (y0 > y1) std::swap(y0, y1);
            ASSERT_GE(p.maxDepth(x0, y0, x1, y1), bruteMax(depth, w, x0, y0, x1, y1))
                << w << "x" << h << " rect " << x0 << "," << y0 << " - " << x1 << "," << y1;
        }
        for (int i = 0; i < 200; ++i) {  // a single pixel is read from level 0 itself
            const int x = px(rng), y = py(rng);
            ASSERT_EQ(p.maxDepth(x, y, x, y), depth[static_cast<size_t>(y) * w + x]);
        }
    }
}

TEST(DepthPyramid, UpdatingARectangleAnswersLikeRebuildingTheWholeImage) {
    std::mt19937 rng(13);
    for (const auto& [w, h] : {std::pair{1, 1}, {7, 5}, {33, 17}, {160, 90}}) {
        auto depth = randomDepth(w, h, rng);
        DepthPyramid updated;
        updated.build(depth.data(), w, h);
        std::uniform_int_distribution<int> px(0, w - 1), py(0, h - 1);
        for (int round = 0; round < 20; ++round) {
            int x0 = px(rng), x1 = px(rng), y0 = py(rng), y1 = py(rng);
            if (x0 > x1) std::swap(x0, x1);
            if (y0 > y1) std::swap(y0, y1);
            // New depths in the rectangle, nearer or further than before.
            auto patch = randomDepth(x1 - x0 + 1, y1 - y0 + 1, rng);
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x) depth[size_t(y) * w + x] = patch[size_t(y - y0) * (x1 - x0 + 1) + (x - x0)];
            ASSERT_TRUE(updated.update(patch.data(), x0, y0, x1, y1));
            DepthPyramid rebuilt;
            rebuilt.build(depth.data(), w, h);
            for (int i = 0; i < 200; ++i) {
                int a0 = px(rng), a1 = px(rng), b0 = py(rng), b1 = py(rng);
                if (a0 > a1) std::swap(a0, a1);
                if (b0 > b1) std::swap(b0, b1);
                ASSERT_EQ(updated.maxDepth(a0, b0, a1, b1), rebuilt.maxDepth(a0, b0, a1, b1))
                    << w << "x" << h << " round " << round << " rect " << a0 << "," << b0 << " - " << a1 << "," << b1;
            }
        }
    }
}

TEST(DepthPyramid, AnUpdateOutsideTheImageOrOfAnAdoptedPyramidChangesNothing) {
    std::mt19937 rng(17);
    const auto depth = randomDepth(9, 7, rng);
    DepthPyramid p;
    const float patch[4] = {0, 0, 0, 0};
    EXPECT_FALSE(p.update(patch, 0, 0, 1, 1));  // empty
    p.build(depth.data(), 9, 7);
    const float before = p.maxDepth(0, 0, 8, 6);
    EXPECT_FALSE(p.update(patch, 8, 6, 9, 7));   // past the last column and row
    EXPECT_FALSE(p.update(patch, -1, 0, 0, 1));  // before the first column
    EXPECT_FALSE(p.update(patch, 2, 2, 1, 3));   // inverted
    EXPECT_EQ(p.maxDepth(0, 0, 8, 6), before);
    DepthPyramid adopted;
    adopted.adopt({std::vector<float>(20, 0.5f)}, 1, 9, 7);  // level 1 of 9x7 is 5x4
    EXPECT_FALSE(adopted.update(patch, 0, 0, 1, 1));
}

TEST(DepthPyramid, ARebuiltPyramidAnswersAsAFreshOneWhateverItHeldBefore) {
    // Its storage is kept between builds: at other sizes, and after levels were adopted.
    std::mt19937 rng(19);
    DepthPyramid reused;
    reused.adopt({std::vector<float>(20, 0.5f)}, 1, 9, 7);
    for (const auto& [w, h] : {std::pair{160, 90}, {7, 5}, {257, 129}, {1, 1}, {160, 90}}) {
        const auto depth = randomDepth(w, h, rng);
        reused.build(depth.data(), w, h);
        DepthPyramid fresh;
        fresh.build(depth.data(), w, h);
        ASSERT_EQ(reused.levelCount(), fresh.levelCount()) << w << "x" << h;
        std::uniform_int_distribution<int> px(0, w - 1), py(0, h - 1);
        for (int i = 0; i < 300; ++i) {
            int x0 = px(rng), x1 = px(rng), y0 = py(rng), y1 = py(rng);
            if (x0 > x1) std::swap(x0, x1);
            if (y0 > y1) std::swap(y0, y1);
            ASSERT_EQ(reused.maxDepth(x0, y0, x1, y1), fresh.maxDepth(x0, y0, x1, y1)) << w << "x" << h;
        }
    }
}

TEST(DepthPyramid, ALowRegionIsSeenAsLowAtTheCoarseLevels) {
    // Near geometry (0.2) over the left half, far (1.0) elsewhere: a rectangle inside the left half
    // is bounded by 0.2 however large it is, so occlusion works for big boxes too.
    const int w = 128, h = 64;
    std::vector<float> depth(static_cast<size_t>(w) * h, 1.0f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w / 2; ++x) depth[static_cast<size_t>(y) * w + x] = 0.2f;
    DepthPyramid p;
    p.build(depth.data(), w, h);
    EXPECT_EQ(p.maxDepth(0, 0, 63, 63), 0.2f);
    EXPECT_EQ(p.maxDepth(10, 3, 40, 60), 0.2f);
    EXPECT_EQ(p.maxDepth(60, 0, 70, 10), 1.0f);
}

TEST(DepthPyramid, AdoptedLevelsAnswerLikeABuiltPyramidOrMoreConservatively) {
    std::mt19937 rng(11);
    const int w = 97, h = 61;
    const auto depth = randomDepth(w, h, rng);
    DepthPyramid built;
    built.build(depth.data(), w, h);
    // Level 1 reduced "elsewhere" (as the GPU does: 2x2 maxima, odd edges their own partners).
    const int w1 = DepthPyramid::levelSize(w, 1), h1 = DepthPyramid::levelSize(h, 1);
    std::vector<float> level1(static_cast<size_t>(w1) * h1);
    for (int y = 0; y < h1; ++y)
        for (int x = 0; x < w1; ++x)
            level1[static_cast<size_t>(y) * w1 + x] =
                bruteMax(depth, w, 2 * x, 2 * y, std::min(2 * x + 1, w - 1), std::min(2 * y + 1, h - 1));
    DepthPyramid adopted;
    adopted.adopt({level1}, 1, w, h);
    EXPECT_EQ(adopted.levelCount(), built.levelCount());
    std::uniform_int_distribution<int> px(0, w - 1), py(0, h - 1);
    for (int i = 0; i < 2000; ++i) {
        int x0 = px(rng), x1 = px(rng), y0 = py(rng), y1 = py(rng);
        if (x0 > x1) std::swap(x0, x1);
        if (y0 > y1) std::swap(y0, y1);
        ASSERT_GE(adopted.maxDepth(x0, y0, x1, y1), built.maxDepth(x0, y0, x1, y1));
        ASSERT_GE(adopted.maxDepth(x0, y0, x1, y1), bruteMax(depth, w, x0, y0, x1, y1));
        // The texel-by-texel descent stops at level 1 there: it proves no more than at level 0,
        // and what it proves holds pixel by pixel. A bound rising to the right.
        const float base = std::uniform_real_distribution<float>(0.0f, 1.0f)(rng);
        auto bound = [&](int bx0, int, int, int) { return base + 0.01f * float(bx0); };
        auto all = [](int, int, int, int) { return true; };
        if (adopted.behindEverywhere(x0, y0, x1, y1, 4, 0.0f, bound, all, 1 << 20)) {
            ASSERT_TRUE(built.behindEverywhere(x0, y0, x1, y1, 4, 0.0f, bound, all, 1 << 20));
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x) ASSERT_GT(bound(x, y, x, y), depth[static_cast<size_t>(y) * w + x]);
        }
    }
}

TEST(DepthPyramid, AnEmptyPyramidIsTheFarPlane) {
    DepthPyramid p;
    EXPECT_TRUE(p.empty());
    EXPECT_EQ(p.maxDepth(0, 0, 10, 10), 1.0f);
}

}  // namespace
}  // namespace vfc
