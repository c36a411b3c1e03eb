// A hierarchy deeper than 65,535 levels, as an engine may build through the API: depths used to
// be 16-bit, and past that the masking stack, indexed by depth, let a deep node overwrite the
// root's mask, so a box wholly outside the frustum came out INSIDE.
#include "cull_test_support.h"

#include <gtest/gtest.h>

namespace vfc::test {
namespace {

TEST(DeepChain, DepthsPast16BitsKeepEveryVerdictExact) {
    constexpr int kChain = 70000;
    HierarchyBuilder b;
    const int32_t root = b.addGroup(HierarchyBuilder::kNoParent);
    int32_t p = root;
    for (int i = 0; i < kChain; ++i) p = b.addGroup(p);
    b.addLeafBox(p, Aabb{{-1, -1, -101}, {1, 1, -99}}, 12);    // inside five planes, through the far one
    b.addLeafBox(root, Aabb{{-60, -1, -51}, {-58, 1, -49}}, 12);  // wholly left of the frustum
    const CullHierarchy h = b.build();
    ASSERT_EQ(h.validate(), std::nullopt);
    ASSERT_EQ(h.maxDepth, static_cast<uint32_t>(kChain + 1));
    const Frustum f = mustMakeFrustum(CameraPose{}, Projection::perspective(glm::radians(60.0), 1.0, 0.1, 100.0), h.coordinateBound);
    const uint32_t outsideNode = h.leafNode[1];
    ASSERT_EQ(classifyExact(f, h.aabb[outsideNode]), Classification::Outside);
    for (const std::string& spec : allCullerConfigs()) {
        auto culler = mustCreate(spec);
        std::vector<uint8_t> verdicts;
        culler->recordVerdicts(&verdicts);
        culler->bind(h);
        VisibleSet visible;
        culler->cull(f, visible, nullptr);
        EXPECT_TRUE(visible.contains(0)) << spec;
        // 0xff: not visited (Culler::recordVerdicts).
        if (outsideNode < verdicts.size() && verdicts[outsideNode] != 0xff)
            EXPECT_NE(static_cast<Classification>(verdicts[outsideNode]), Classification::Inside) << spec;
    }
}

}  // namespace
}  // namespace vfc::test
