// The paper's culler's per-frame data, prepared from the frustum's exact description: n/p-vertex
// indices, the octant geometry and when the octant test may be used at all.
#include "cull/vfc_frame.h"
#include "cull_test_support.h"
#include "vfc/math/exact_classify.h"

#include <gtest/gtest.h>

namespace vfc {
namespace {

using test::mustMakeFrustum;

CameraPose tiltedPose() {
    CameraPose pose;
    pose.position = {3, -2, 5};
    pose.orientation = glm::angleAxis(0.7, glm::normalize(glm::dvec3(1, 2, -1)));
    return pose;
}

TEST(VfcFrame, VertexIndicesFollowTheNormalSigns) {
    const Frustum f = mustMakeFrustum(tiltedPose(), Projection::perspective(glm::radians(70.0), 1.5, 0.3, 250));
    VfcFrame fr;
    prepareVfcFrame(f, kPerformerPlaneOrder, false, fr);
    for (const PlaneRecord& r : fr.ordered[kNoPlane]) {
        EXPECT_EQ(r.n, f.planes[r.id].n);
        EXPECT_EQ(r.dOut, f.planes[r.id].d - f.slack);
        EXPECT_EQ(r.dIn, f.planes[r.id].d + f.slack);
        for (int a = 0; a < 3; ++a) {
            // The p-vertex is the box corner farthest along the normal, the n-vertex the nearest.
            EXPECT_EQ(r.pIndex[a], r.n[a] >= 0 ? a + 3 : a) << "plane " << int(r.id) << " axis " << a;
            EXPECT_EQ(r.nIndex[a] % 3, a);
            EXPECT_NE(r.nIndex[a], r.pIndex[a]);
        }
    }
}

TEST(VfcFrame, OctantTablesOnlyForSymmetricFrusta) {
    Projection p = Projection::perspective(glm::radians(70.0), 1.5, 0.3, 250);
    VfcFrame fr;
    prepareVfcFrame(mustMakeFrustum(tiltedPose(), p), kPerformerPlaneOrder, true, fr);
    EXPECT_TRUE(fr.octantUsable);
    for (int o = 0; o < 8; ++o) EXPECT_EQ(fr.octantCount[o][kNoPlane], 3);
    prepareVfcFrame(mustMakeFrustum(tiltedPose(), p), kPerformerPlaneOrder, false, fr);
    EXPECT_FALSE(fr.octantUsable) << "the octant option is off";
    p.left += 0.1, p.right += 0.1;
    prepareVfcFrame(mustMakeFrustum(tiltedPose(), p), kPerformerPlaneOrder, true, fr);
    EXPECT_FALSE(fr.octantUsable) << "off-axis frustum";
}

TEST(OctantFrame, CentreAxesAndDepthsOfASymmetricFrustum) {
    const CameraPose pose = tiltedPose();
    const Frustum f = mustMakeFrustum(pose, Projection::perspective(glm::radians(90.0), 1.0, 2, 100));
    const OctantFrame o = prepareOctantFrame(f);
    EXPECT_FLOAT_EQ(o.midDepth, 51.0f);
    EXPECT_FLOAT_EQ(o.halfDepth, 49.0f);
    const glm::dvec3 c{o.center};
    EXPECT_NEAR(glm::length(c - (pose.position + pose.forward() * 51.0)), 0.0, 1e-5);
    // The centre is halfDepth inside the near and the far plane.
    EXPECT_NEAR(glm::dot(glm::dvec3(f.exactPlanes[kNear]), c) + f.exactPlanes[kNear].w, -49.0, 1e-4);
    EXPECT_NEAR(glm::dot(glm::dvec3(f.exactPlanes[kFar]), c) + f.exactPlanes[kFar].w, -49.0, 1e-4);
    EXPECT_NEAR(glm::length(glm::dvec3(o.rightAxis) - pose.right()), 0.0, 1e-6);
    EXPECT_NEAR(glm::length(glm::dvec3(o.upAxis) - pose.up()), 0.0, 1e-6);
    EXPECT_NEAR(glm::length(glm::dvec3(o.forwardAxis) - pose.forward()), 0.0, 1e-6);
    // 90 degrees: t = 1, so the slope is 1/2, shaved just below.
    EXPECT_LT(o.radiusSlope, 0.5f);
    EXPECT_NEAR(o.radiusSlope, 0.5f, 1e-5f);
    // The paper's d, the centre's distance to the nearest plane: a side plane, 51 sin 45 deg away;
    // for a shallow frustum, the near and far planes.
    EXPECT_NEAR(paperOctantRadius(f), 51.0 * std::sin(glm::radians(45.0)), 1e-4);
    const Frustum shallow = mustMakeFrustum(pose, Projection::perspective(glm::radians(90.0), 1.0, 2, 10));
    EXPECT_NEAR(paperOctantRadius(shallow), 4.0, 1e-5);
}

// Section 2.1.3 claims that any BV whose bounding sphere has radius below d, the distance from
// the frustum centre to its nearest plane, may be classified by its octant's three outer planes.
// For boxes that is not true near the apex: this thin box has its centre in the left half, lies
// inside the left, bottom and near planes, yet crosses the right plane.
TEST(OctantTest, PaperRadiusBoundIsUnsafeForBoxes) {
    const Frustum f = mustMakeFrustum({}, Projection::perspective(glm::radians(90.0), 1.0, 1, 100));
    // Long axis u in the view xz plane, thin across it.
    const glm::dvec3 u = glm::normalize(glm::dvec3(1.2, 0, 0.2));
    const glm::dvec3 c{-0.1, -0.01, -1.21};
    Obb box{glm::vec3(c), glm::mat3(glm::dmat3(u, glm::dvec3(0, 1, 0), glm::cross(u, glm::dvec3(0, 1, 0)))),
            glm::vec3(1.2f, 0.005f, 0.005f)};
    const double r = glm::length(glm::dvec3(box.half));
    ASSERT_LT(r, paperOctantRadius(f)) << "the paper's condition holds";
    auto planeRange = [&](int p) {
        double lo = 1e300, hi = -1e300;
        for (int k = 0; k < 8; ++k) {
            const double d = glm::dot(glm::dvec3(f.exactPlanes[p]), glm::dvec3(box.corner(k))) + f.exactPlanes[p].w;
            lo = std::min(lo, d), hi = std::max(hi, d);
        }
        return std::pair{lo, hi};
    };
    // Inside the three outer planes of its octant (left, bottom, near) ...
    EXPECT_LT(planeRange(kLeft).second, 0);
    EXPECT_LT(planeRange(kBottom).second, 0);
    EXPECT_LT(planeRange(kNear).second, 0);
    // ... so the three-plane test would say INSIDE, but the box crosses the right plane.
    EXPECT_GT(planeRange(kRight).second, 0);
    EXPECT_EQ(classifyExact(f, box), Classification::Intersecting);
    // Our bound refuses the octant shortcut for it.
    const double depth = -c.z;
    EXPECT_GT(r, prepareOctantFrame(f).radiusSlope * depth);
}

}  // namespace
}  // namespace vfc
