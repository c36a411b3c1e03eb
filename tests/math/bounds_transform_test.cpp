// The volumes moving objects are refit with (hierarchy_refit.h): an OBB and a sphere carried by a
// matrix, and the box with fixed axes around other boxes. Each must contain what it stands for
// (the image of every point of the original, every corner of every child) for any affine matrix,
// be the image itself for a rigid motion, and keep NaN as NaN (never culled).
#include "vfc/math/bounds.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace vfc {
namespace {

struct Draws {
    std::mt19937 rng{17};
    std::uniform_real_distribution<float> u{-1.0f, 1.0f};
    glm::vec3 vec(float scale) { return glm::vec3(u(rng), u(rng), u(rng)) * scale; }
    glm::mat3 rotation() {
        const glm::quat q = glm::normalize(glm::quat(u(rng), u(rng), u(rng), u(rng)));
        return glm::mat3_cast(q);
    }
    Obb obb() {
        Obb b;
        b.center = vec(50.0f);
        b.axes = rotation();
        b.half = glm::abs(vec(5.0f)) + glm::vec3(0.01f);
        return b;
    }
    glm::mat4 rigid() { return glm::translate(glm::mat4(1.0f), vec(100.0f)) * glm::mat4(rotation()); }
    glm::mat4 affine() {  // shear and non-uniform scale too
        glm::mat4 m = rigid();
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) m[c][r] += 0.5f * u(rng);
        return m;
    }
};

glm::vec3 apply(const glm::mat4& m, const glm::vec3& p) { return glm::vec3(m * glm::vec4(p, 1.0f)); }

TEST(TransformObb, HoldsTheImageOfEveryPointForAnyMatrixAndIsTheImageForARigidOne) {
    Draws d;
    for (int trial = 0; trial < 2000; ++trial) {
        const Obb b = d.obb();
        const bool rigid = trial % 2 == 0;
        const glm::mat4 m = rigid ? d.rigid() : d.affine();
        const Obb t = transformObb(m, b);
        for (int k = 0; k < 8; ++k) ASSERT_TRUE(contains(t, apply(m, b.corner(k)), 1e-6f)) << trial;
        for (int k = 0; k < 8; ++k) {
            const glm::vec3 inside = b.center + b.axes * (d.vec(1.0f) * b.half);
            ASSERT_TRUE(contains(t, apply(m, inside), 1e-6f)) << trial;
        }
        if (rigid) {  // the same extents, up to the rounding pad (a few ulps of the coordinates)
            const float pad = 2e-6f * (glm::length(t.center) + glm::length(b.half) + 1.0f);
            for (int a = 0; a < 3; ++a) EXPECT_NEAR(t.half[a], b.half[a], pad) << trial;
        }
    }
    const Obb nan{glm::vec3(NAN), glm::mat3(1.0f), glm::vec3(NAN)};
    EXPECT_FALSE(isFinite(transformObb(glm::mat4(1.0f), nan))) << "NaN stays NaN: never culled";
    EXPECT_TRUE(transformObb(glm::mat4(1.0f), Obb{}).empty());
}

TEST(TransformSphere, HoldsTheImageOfEveryPointAndKeepsItsRadiusUnderARigidMotion) {
    Draws d;
    for (int trial = 0; trial < 2000; ++trial) {
        const Sphere s{d.vec(50.0f), 0.1f + std::fabs(d.u(d.rng)) * 5.0f};
        const bool rigid = trial % 2 == 0;
        const glm::mat4 m = rigid ? d.rigid() : d.affine();
        const Sphere t = transformSphere(m, s);
        for (int k = 0; k < 16; ++k) {
            const glm::vec3 dir = glm::normalize(d.vec(1.0f) + glm::vec3(1e-3f));
            ASSERT_TRUE(contains(t, apply(m, s.center + dir * s.radius), 1e-6f)) << trial;
        }
        if (rigid) {
            EXPECT_NEAR(t.radius, s.radius, 2e-6f * (glm::length(t.center) + s.radius + 1.0f)) << trial;
        }
    }
    EXPECT_FALSE(isFinite(transformSphere(glm::mat4(1.0f), Sphere{glm::vec3(NAN), NAN})));
    EXPECT_FALSE(isFinite(transformAabb(glm::mat4(1.0f), Aabb{glm::vec3(NAN), glm::vec3(NAN)})));
}

TEST(ObbInAxes, HoldsEveryCornerOfEveryBoxAndIsTheUnionAlongItsAxes) {
    Draws d;
    for (int trial = 0; trial < 500; ++trial) {
        ObbInAxes acc(d.rotation());
        std::vector<Obb> children;
        for (int c = 0; c < 1 + trial % 9; ++c) children.push_back(d.obb());
        for (const Obb& c : children) acc.add(c);
        acc.add(Obb{});  // an empty child adds nothing
        const Obb r = acc.result();
        for (const Obb& c : children)
            for (int k = 0; k < 8; ++k) ASSERT_TRUE(contains(r, c.corner(k), 1e-6f)) << trial;
        // Tight: along each axis some child corner reaches (within rounding) each face.
        for (int a = 0; a < 3; ++a) {
            float lo = INFINITY, hi = -INFINITY;
            for (const Obb& c : children)
                for (int k = 0; k < 8; ++k) {
                    const float x = glm::dot(c.corner(k) - r.center, r.axes[a]);
                    lo = std::min(lo, x), hi = std::max(hi, x);
                }
            EXPECT_NEAR(hi, r.half[a], 1e-3f) << trial;
            EXPECT_NEAR(lo, -r.half[a], 1e-3f) << trial;
        }
    }
    EXPECT_TRUE(ObbInAxes(glm::mat3(1.0f)).result().empty());
}

}  // namespace
}  // namespace vfc
