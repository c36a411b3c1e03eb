#include "math/frustum_test_support.h"
#include "vfc/math/exact_classify.h"
#include "vfc/math/frustum.h"
#include "math/splitmix64.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vfc {
namespace {

using test::mustMakeFrustum;

TEST(Frustum, PlanesMatchGribbHartmannExtraction) {
    CameraPose pose;
    pose.position = {3, -2, 5};
    pose.orientation = glm::angleAxis(0.7, glm::normalize(glm::dvec3(1, 2, -1)));
    for (bool offAxis : {false, true}) {
        Projection p = Projection::perspective(glm::radians(70.0), 1.5, 0.3, 250);
        if (offAxis) p.left += 0.1, p.right += 0.25, p.bottom -= 0.05;
        const Frustum f = mustMakeFrustum(pose, p);
        const glm::dmat4 m = p.matrix() * pose.viewMatrix();
        auto row = [&](int r) { return glm::dvec4(m[0][r], m[1][r], m[2][r], m[3][r]); };
        // Outward planes: -(row3 + row0) is the left plane, -(row3 - row0) the right one, ...
        const glm::dvec4 expected[6] = {-(row(3) + row(0)), -(row(3) - row(0)), -(row(3) + row(1)),
                                        -(row(3) - row(1)), -(row(3) + row(2)), -(row(3) - row(2))};
        for (int i = 0; i < 6; ++i) {
            const glm::dvec4 e = expected[i] / glm::length(glm::dvec3(expected[i]));
            for (int k = 0; k < 4; ++k) EXPECT_NEAR(f.exactPlanes[i][k], e[k], 1e-9) << "plane " << i;
        }
    }
}

TEST(Frustum, CornersLieOnTheirPlanes) {
    const Frustum f = mustMakeFrustum({}, Projection::perspective(1.0, 2.0, 0.5, 80));
    for (const auto& c : f.exactCorners)
        for (const auto& p : f.exactPlanes) EXPECT_LE(glm::dot(glm::dvec3(p), c) + p.w, 1e-9);
}

// The side planes are exact far below the slack even where the eye is 10^7 m out and the near
// rectangle 10^-4 m across: points on the true planes (the pose's own rotation, the
// projection's own extents) at the far end lie within a sixteenth of the slack of them. From
// world-space corners they were off by up to 118 times the slack.
TEST(Frustum, SidePlanesStayFarWithinTheSlackFarFromTheOrigin) {
    SplitMix64 rng(20261225);
    double worst = 0.0;
    for (int trial = 0; trial < 2000; ++trial) {
        CameraPose pose;
        const double out = std::pow(10.0, rng.uniform(5.0, 7.0));
        pose.position = glm::dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)) * out;
        pose.orientation = glm::normalize(glm::dquat(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1),
                                                     rng.uniform(-1, 1)));
        const double nearDist = std::pow(10.0, rng.uniform(-5.0, -2.0));
        const double farDist = std::pow(10.0, rng.uniform(6.0, 9.0));
        Projection p = Projection::perspective(glm::radians(rng.uniform(0.5, 170.0)), std::pow(10.0, rng.uniform(-2.0, 2.0)),
                                               nearDist, farDist);
        if (trial % 3 == 0) p.left += 0.3 * (p.right - p.left), p.bottom -= 0.2 * (p.top - p.bottom);
        const Frustum f = mustMakeFrustum(pose, p, static_cast<float>(2.0 * out));
        const glm::dmat3 rotation = glm::mat3_cast(pose.orientation);
        const double k = farDist / nearDist;
        // Each side plane's two far corners (the frustum's corner order: bit 0 right, bit 1 top).
        const int ends[4][2] = {{0, 2}, {1, 3}, {0, 1}, {2, 3}};
        for (int plane = 0; plane < 4; ++plane)
            for (double t : {0.0, 0.5, 1.0}) {
                auto corner = [&](int c) {
                    return glm::dvec3((c & 1) ? p.right : p.left, (c & 2) ? p.top : p.bottom, -nearDist) * k;
                };
                const glm::dvec3 onPlane = (1.0 - t) * corner(ends[plane][0]) + t * corner(ends[plane][1]);
                const glm::dvec3 world = pose.position + rotation * onPlane;
                const double d = glm::dot(glm::dvec3(f.exactPlanes[plane]), world) + f.exactPlanes[plane].w;
                worst = std::max(worst, std::fabs(d) / f.slack);
                ASSERT_LE(std::fabs(d), f.slack / 16.0) << "trial " << trial << " plane " << plane << " t " << t;
            }
    }
    std::printf("largest side-plane error at the far end: %.2g of the slack\n", worst);
}

TEST(Frustum, DegenerateProjectionsAreClearErrors) {
    Frustum f;
    const Projection good = Projection::perspective(1.0, 1.0, 0.1, 100);
    Projection p = good;
    p.nearDist = 0;
    EXPECT_EQ(*makeFrustum({}, p, 1, f), "near plane distance must be > 0");
    p = good, p.nearDist = -1;
    EXPECT_TRUE(makeFrustum({}, p, 1, f));
    p = good, p.farDist = p.nearDist;
    EXPECT_EQ(*makeFrustum({}, p, 1, f), "far plane distance must be greater than near");
    EXPECT_TRUE(makeFrustum({}, Projection::perspective(0.0, 1.0, 0.1, 100), 1, f));  // zero fov
    p = good, p.left = NAN;
    EXPECT_TRUE(makeFrustum({}, p, 1, f));
    CameraPose bad;
    bad.orientation = glm::dquat(0, 0, 0, 0);
    EXPECT_TRUE(makeFrustum(bad, good, 1, f));
    bad = {}, bad.position.x = INFINITY;
    EXPECT_TRUE(makeFrustum(bad, good, 1, f));
}

TEST(ExactClassify, KnownCases) {
    const Frustum f = mustMakeFrustum({}, Projection::perspective(glm::radians(90.0), 1.0, 1, 100));
    EXPECT_EQ(classifyExact(f, Aabb{{-1, -1, -11}, {1, 1, -9}}), Classification::Inside);
    EXPECT_EQ(classifyExact(f, Aabb{{-1, -1, 1}, {1, 1, 3}}), Classification::Outside);  // behind
    EXPECT_EQ(classifyExact(f, Aabb{{-1, -1, -101}, {1, 1, -99}}), Classification::Intersecting);
    EXPECT_EQ(classifyExact(f, Sphere{{0, 0, -50}, 1}), Classification::Inside);
    EXPECT_EQ(classifyExact(f, Sphere{{0, 0, -50}, 70}), Classification::Intersecting);
    // Near the corner of the far plane: outside every plane's test radius region but close to two
    // planes at once. The plane tests alone cannot reject it; the exact test does.
    const glm::dvec3 corner = f.exactCorners[7];
    const glm::dvec3 out = corner + glm::normalize(glm::dvec3(1, 1, -1)) * 3.0;
    const Sphere s{glm::vec3(out), 2.5f};
    EXPECT_EQ(classifyExact(f, s), Classification::Outside);
    EXPECT_NEAR(distanceToFrustum(f, out), 3.0, 0.5);
    // A box that straddles the eye is intersecting; so is the frustum inside a huge box.
    EXPECT_EQ(classifyExact(f, Aabb{{-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}}), Classification::Outside);
    EXPECT_EQ(classifyExact(f, Aabb{{-0.5, -0.5, -1.5}, {0.5, 0.5, 0.5}}), Classification::Intersecting);
    EXPECT_EQ(classifyExact(f, Aabb{glm::vec3(-1e4f), glm::vec3(1e4f)}), Classification::Intersecting);
    // Non-finite and empty volumes are never outside.
    EXPECT_EQ(classifyExact(f, Aabb{}), Classification::Intersecting);
    EXPECT_EQ(classifyExact(f, Sphere{glm::vec3(NAN), 1}), Classification::Intersecting);
}

// A needle frustum 1.7·10^6 m out: its near corners, 2.5·10^-10 m apart, round to one point in
// double. A sphere behind the eye, within its radius of the near plane but farther than that
// from the apex, is outside; the collapsed near face used to count as a face whose inside held
// the sphere's projection.
TEST(ExactClassify, ANeedleFrustumsCollapsedNearFaceIsItsApex) {
    CameraPose pose;
    pose.position = {1.7e6, 6.4e5, 2.6e5};
    const Frustum f = mustMakeFrustum(pose, Projection::perspective(glm::radians(0.0028), 0.0096, 1.05e-5, 5.8e6), 2e6f);
    ASSERT_LT(glm::length(f.exactCorners[3] - f.exactCorners[0]), 1e-9) << "the near face is meant to collapse";
    const glm::dvec3 center = pose.position + glm::dvec3(23000, 28000, 17571);  // behind the eye (it looks down -z)
    const double apexDistance = glm::length(center - pose.position);
    EXPECT_NEAR(distanceToFrustum(f, center), apexDistance, 1e-6 * apexDistance);
    EXPECT_EQ(classifyExact(f, Sphere{glm::vec3(center), 35000.0f}), Classification::Outside);
    EXPECT_EQ(classifyExact(f, Sphere{glm::vec3(center), 41000.0f}), Classification::Intersecting);
    // The side faces keep their inside: a point 1 m outside the middle of the left face, far out
    // along the needle, is 1 m from the frustum, not as far as the face's edges.
    const glm::dvec3 onLeftFace = 0.5 * (0.5 * (f.exactCorners[0] + f.exactCorners[4]) + 0.5 * (f.exactCorners[2] + f.exactCorners[6]));
    const glm::dvec3 outside = onLeftFace + glm::dvec3(f.exactPlanes[kLeft]);
    EXPECT_NEAR(distanceToFrustum(f, outside), 1.0, 1e-3);
    EXPECT_EQ(classifyExact(f, Sphere{glm::vec3(outside), 5.0f}), Classification::Intersecting);
}

}  // namespace
}  // namespace vfc
