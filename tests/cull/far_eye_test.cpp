// A camera far from the origin with a tiny near plane and a far plane 10^7 m out: boxes 50 m
// inside a side plane near the far end are visible, and no culler may cull them. Before the side
// planes came from view space (docs/culling.md, "What every culler guarantees"), 145 of the 148
// culling configurations culled such a box, and the exact reference agreed with them: it reads
// the same planes.
#include "cull_test_support.h"

#include <gtest/gtest.h>

namespace vfc::test {
namespace {

TEST(FarEye, NoCullerCullsABoxJustInsideASidePlaneAtTheFarEnd) {
    const double out = 1e7, nearDist = 1e-4, farDist = 1e7;
    const Projection proj = Projection::perspective(glm::radians(60.0), 1.5, nearDist, farDist);
    const std::vector<std::string> specs = allCullerConfigs();
    Rng rng(7);
    for (int trial = 0; trial < 12; ++trial) {
        CameraPose pose;
        pose.position = glm::dvec3(out, -0.7 * out, 0.3 * out);
        pose.orientation = rng.rotation();
        const glm::dmat3 rotation = glm::mat3_cast(pose.orientation);
        // Per side plane: the middle of its edge at 0.9 of the far distance, moved 50 m inward
        // along the true plane's normal (view space: the plane through the eye and the near edge).
        const double z = 0.9 * farDist, k = z / nearDist;
        const glm::dvec3 onPlane[4] = {{proj.left * k, 0, -z}, {proj.right * k, 0, -z}, {0, proj.bottom * k, -z}, {0, proj.top * k, -z}};
        const glm::dvec3 outward[4] = {{-nearDist, 0, -proj.left}, {nearDist, 0, proj.right}, {0, -nearDist, -proj.bottom},
                                       {0, nearDist, proj.top}};
        HierarchyBuilder b;
        const int32_t root = b.addGroup(HierarchyBuilder::kNoParent);
        for (int p = 0; p < 4; ++p) {
            const glm::vec3 c(pose.position + rotation * (onPlane[p] - glm::normalize(outward[p]) * 50.0));
            b.addLeafBox(root, Aabb{c - 1.0f, c + 1.0f}, 12);
        }
        const CullHierarchy h = b.build();
        const Frustum f = mustMakeFrustum(pose, proj, h.coordinateBound);
        for (uint32_t leaf = 0; leaf < 4; ++leaf)
            ASSERT_NE(classifyExact(f, h.aabb[h.leafNode[leaf]]), Classification::Outside) << "trial " << trial << " leaf " << leaf;
        for (const std::string& spec : specs) {
            auto culler = mustCreate(spec);
            culler->bind(h);
            VisibleSet visible;
            culler->cull(f, visible, nullptr);
            for (uint32_t leaf = 0; leaf < 4; ++leaf)
                ASSERT_TRUE(visible.contains(leaf)) << spec << " culls leaf " << leaf << " (trial " << trial << ")";
        }
    }
}

}  // namespace
}  // namespace vfc::test
