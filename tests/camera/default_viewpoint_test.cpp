// Where a scene without cameras opens: the whole model framed, looking at its centre, for every
// window shape, checked on the viewpoint itself (its frustum holds the model's bounding sphere).
// Frames rendered from it are checked in tests/app/headless/default_view_test.cpp.
#include "camera/default_viewpoint.h"
#include "vfc/math/frustum.h"
#include "test_scene.h"

#include <gtest/gtest.h>

#include <string>

namespace vfc::test {
namespace {

constexpr double kAspects[] = {0.4, 1.0, 16.0 / 9.0, 3.0};
constexpr float kScales[] = {1e-5f, 0.01f, 100.0f};  // a 40 um part, a 40 unit one, a 400 km one

TEST(DefaultViewpoint, HoldsTheModelsBoundingSphereAtEveryAspect) {
    for (const float scale : kScales) {
        const Scene scene = makeOffCentrePartScene(scale);
        const CullHierarchy& h = scene.authored.bvh;
        const glm::dvec3 lo(h.aabb[0].min), hi(h.aabb[0].max);
        const glm::dvec3 centre = 0.5 * (lo + hi);
        const double radius = 0.5 * glm::length(hi - lo);
        for (const double aspect : kAspects) {
            SCOPED_TRACE("scale " + std::to_string(scale) + ", aspect " + std::to_string(aspect));
            const Viewpoint vp = defaultViewpoint(scene, HierarchyKind::Authored, aspect);
            const Projection proj = Projection::perspective(vp.fovY, aspect, vp.nearDist, vp.farDist);
            Frustum f;
            ASSERT_EQ(makeFrustum(vp.pose, proj, h.coordinateBound, f), std::nullopt);
            // Every plane (the four sides, near and far) has the whole sphere on its inner side.
            for (int k = 0; k < kPlaneCount; ++k) {
                const glm::dvec4& pl = f.exactPlanes[k];
                const double signedDistance = (glm::dot(glm::dvec3(pl), centre) + pl.w) / glm::length(glm::dvec3(pl));
                EXPECT_LT(signedDistance, -radius) << "plane " << k;
            }
            // Looking at the centre: it lies on the view axis.
            const glm::dvec3 toCentre = glm::normalize(centre - vp.pose.position);
            EXPECT_NEAR(glm::length(glm::cross(vp.pose.forward(), toCentre)), 0.0, 1e-9);
            EXPECT_GT(glm::dot(vp.pose.forward(), toCentre), 0.0);
        }
    }
}

}  // namespace
}  // namespace vfc::test
