#include "app/viewer/debug_lines.h"

#include "scene/test_scene.h"

#include <gtest/gtest.h>

namespace vfc {
namespace {

constexpr size_t kBoxVertices = 24;  // 12 edges, two vertices each

// Leaves removed by the occlusion stage (in the frustum set, not drawn) get one box each, in the
// occlusion colour; kept and frustum-culled leaves get none.
TEST(OccludedLeafBoxes, OneBoxPerLeafTheOcclusionStageRemoved) {
    const Scene scene = test::makeCubeGridScene();
    const CullHierarchy& h = scene.authored.bvh;
    ASSERT_GE(h.leafCount(), 6u);
    VisibleSet frustum, drawn;
    frustum.addRange(1, 5);  // leaf 0 and leaves from 5 on: frustum-culled
    drawn.addLeaf(1);
    drawn.addLeaf(4);
    std::vector<LineVertex> out;
    appendOccludedLeafBoxes(h, frustum, drawn, out);
    ASSERT_EQ(out.size(), 2 * kBoxVertices) << "leaves 2 and 3 were removed";
    for (size_t box = 0; box < 2; ++box) {
        const Aabb& b = h.aabb[h.leafNode[2 + box]];
        for (size_t k = 0; k < kBoxVertices; ++k) {
            const LineVertex& v = out[box * kBoxVertices + k];
            EXPECT_TRUE(glm::all(glm::greaterThanEqual(v.position, b.min)) &&
                        glm::all(glm::lessThanEqual(v.position, b.max)))
                << "box " << box << " vertex " << k << " lies off leaf " << 2 + box;
            EXPECT_EQ(v.color, out[0].color);
        }
    }
    // Not the frustum stage's red (appendVerdictBoxes' outside colour): blue dominates.
    EXPECT_GT(out[0].color.b, out[0].color.r);

    out.clear();
    appendOccludedLeafBoxes(h, frustum, frustum, out);
    EXPECT_TRUE(out.empty()) << "nothing removed, no box";
}

}  // namespace
}  // namespace vfc
