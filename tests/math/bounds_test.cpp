#include "vfc/math/bounds.h"

#include "math/point_set_fit.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace vfc {
namespace {

std::vector<glm::vec3> randomPoints(std::mt19937& rng, int n, float scale, glm::vec3 offset) {
    std::uniform_real_distribution<float> u(-scale, scale);
    std::vector<glm::vec3> pts(n);
    for (auto& p : pts) p = offset + glm::vec3(u(rng), u(rng) * 0.3f, u(rng) * 0.05f);
    return pts;
}

TEST(Bounds, ConstructionsContainEveryPoint) {
    std::mt19937 rng(1);
    for (int trial = 0; trial < 200; ++trial) {
        const float scale = std::pow(10.0f, float(trial % 7) - 2.0f);
        const glm::vec3 offset = glm::vec3(trial % 3 == 0 ? 1e5f : 0.0f, 3.0f, -7.0f);
        const auto pts = randomPoints(rng, 1 + trial % 50, scale, offset);
        const Aabb a = aabbFromPoints(pts);
        const Sphere s = sphereFromPoints(pts);
        const Obb o = obbFromPoints(pts);
        for (const auto& p : pts) {
            EXPECT_TRUE(contains(a, Aabb{p, p}));
            EXPECT_TRUE(contains(s, p)) << "trial " << trial;
            EXPECT_TRUE(contains(o, p)) << "trial " << trial;
        }
        // The derived volumes enclose the box they came from.
        EXPECT_TRUE(contains(sphereAround(a), Sphere{a.center(), 0.0f}));
        EXPECT_TRUE(contains(aabbAround(o), a)) << "trial " << trial << " " << a.min.x << " " << aabbAround(o).min.x << " " << a.max.y << " " << aabbAround(o).max.y;
    }
}

TEST(Bounds, ObbFollowsElongatedPointSets) {
    // Points along a diagonal line: the OBB must be much thinner than the AABB.
    std::vector<glm::vec3> pts;
    for (int i = 0; i <= 100; ++i) pts.push_back(glm::vec3(float(i), float(i), 0.0f) * 0.1f);
    const Obb o = obbFromPoints(pts);
    const Aabb a = aabbFromPoints(pts);
    EXPECT_LT(o.half.x * o.half.y + o.half.y * o.half.z + o.half.x * o.half.z,
              0.1f * (a.extent().x * a.extent().y));
}

TEST(Bounds, EmptyAndNonFinite) {
    EXPECT_TRUE(aabbFromPoints({}).empty());
    EXPECT_TRUE(sphereFromPoints({}).empty());
    EXPECT_TRUE(obbFromPoints({}).empty());
    Aabb nan{glm::vec3(NAN), glm::vec3(1.0f)};
    EXPECT_FALSE(isFinite(nan));
}

// The fits over a visitor (math/point_set_fit.h, for point sets too large to copy) are the array
// fits, bit for bit: a visitor that walks boxes' corners again gives what copying them gives.
TEST(PointSetFit, VisitorFitsEqualArrayFitsBitForBit) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-100.0f, 100.0f);
    auto same = [](const auto& a, const auto& b) { return std::memcmp(&a, &b, sizeof(a)) == 0; };
    for (int trial = 0; trial < 50; ++trial) {
        std::vector<Obb> boxes(1 + rng() % 300);
        for (auto& b : boxes) {
            const glm::vec3 lo(u(rng), u(rng), u(rng));
            b = obbFromPoints(std::vector<glm::vec3>{lo, lo + glm::vec3(1, 2, 0.5f), lo + glm::vec3(0.3f, -1, 2), lo + glm::vec3(2, 0, 0)});
        }
        if (trial % 10 == 9) boxes[rng() % boxes.size()].center.y = std::numeric_limits<float>::infinity();
        std::vector<glm::vec3> corners;
        for (const auto& b : boxes)
            for (int k = 0; k < 8; ++k) corners.push_back(b.corner(k));
        auto each = [&boxes](const auto& f) {
            for (const auto& b : boxes)
                for (int k = 0; k < 8; ++k) f(b.corner(k));
        };
        EXPECT_TRUE(same(point_fit::obbOf(each), obbFromPoints(corners))) << trial;
        EXPECT_TRUE(same(point_fit::aabbOf(each), aabbFromPoints(corners))) << trial;
        EXPECT_TRUE(same(point_fit::obbWithAxesOf(each, boxes[0].axes), obbFromPointsWithAxes(corners, boxes[0].axes))) << trial;
    }
    auto none = [](const auto&) {};
    EXPECT_TRUE(point_fit::obbOf(none).empty());
    EXPECT_TRUE(point_fit::aabbOf(none).empty());
}

}  // namespace
}  // namespace vfc
