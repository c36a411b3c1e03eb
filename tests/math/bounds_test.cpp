#include "vfc/math/bounds.h"

#include <gtest/gtest.h>

#include <random>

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

}  // namespace
}  // namespace vfc
