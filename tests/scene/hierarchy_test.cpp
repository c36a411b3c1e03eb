// The scene's culling hierarchy: the builder's depth-first layout and leaf ranges, and the
// visible set's merged leaf ranges.
#include "vfc/scene/hierarchy_builder.h"
#include "vfc/scene/visible_set.h"

#include <gtest/gtest.h>

namespace vfc {
namespace {

TEST(VisibleSet, IntersectionKeepsTheLeavesInBoth) {
    VisibleSet a, b;
    a.addRange(0, 10);
    a.addRange(20, 30);
    a.addLeaf(40);
    b.addRange(5, 25);
    b.addRange(29, 41);
    const VisibleSet both = intersection(a, b);
    EXPECT_EQ(both.leaves(), (std::vector<uint32_t>{5, 6, 7, 8, 9, 20, 21, 22, 23, 24, 29, 40}));
    EXPECT_EQ(intersection(b, a), both);
    EXPECT_TRUE(intersection(a, VisibleSet{}).ranges().empty());
    EXPECT_EQ(intersection(a, a), a);
}

TEST(VisibleSet, RangesMergeAndExpand) {
    VisibleSet v;
    v.addLeaf(3);
    v.addLeaf(4);
    v.addRange(5, 9);
    v.addLeaf(12);
    ASSERT_EQ(v.ranges().size(), 2u);
    EXPECT_EQ(v.leafCount(), 7u);
    EXPECT_TRUE(v.contains(8));
    EXPECT_FALSE(v.contains(9));
    EXPECT_TRUE(v.contains(12));
    EXPECT_EQ(v.leaves(), (std::vector<uint32_t>{3, 4, 5, 6, 7, 8, 12}));
}

TEST(HierarchyBuilder, DepthFirstLayoutAndLeafRanges) {
    HierarchyBuilder b;
    const int32_t root = b.addGroup(HierarchyBuilder::kNoParent);
    const int32_t g1 = b.addGroup(root);
    const int32_t g2 = b.addGroup(root);
    b.addLeafBox(g2, Aabb{{0, 0, 0}, {1, 1, 1}}, 10);
    b.addLeafBox(g1, Aabb{{2, 0, 0}, {3, 1, 1}}, 20);
    b.addLeafBox(g1, Aabb{{4, 0, 0}, {5, 1, 1}}, 30);
    const CullHierarchy h = b.build();
    ASSERT_FALSE(h.validate());
    ASSERT_EQ(h.nodeCount(), 6u);
    // Depth-first, children in insertion order: root, g1, leaf20, leaf30, g2, leaf10.
    EXPECT_EQ(h.subtreeEnd[0], 6u);
    EXPECT_EQ(h.subtreeEnd[1], 4u);
    EXPECT_EQ(h.leafTriangles, (std::vector<uint32_t>{20, 30, 10}));
    EXPECT_EQ(h.leafBegin[4], 2u);
    EXPECT_EQ(h.leafEnd[1], 2u);
    EXPECT_EQ(h.trianglesInLeafRange(0, 3), 60u);
    EXPECT_EQ(h.maxDepth, 2);
    EXPECT_FLOAT_EQ(h.aabb[0].max.x, 5.0f);
    EXPECT_TRUE(contains(h.sphere[0], h.sphere[5]));
}

}  // namespace
}  // namespace vfc
