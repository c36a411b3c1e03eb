// The scene's culling hierarchy: the builder's depth-first layout and leaf ranges, and the
// visible set's merged leaf ranges.
#include "hierarchy_equality.h"
#include "vfc/scene/hierarchy_builder.h"
#include "vfc/scene/visible_set.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <cmath>
#include <random>
#include <vector>

namespace vfc {
namespace {

// Two overlapping sets: a = [0, 10) [20, 30) {40}, b = [5, 25) [29, 41).
struct TwoSets {
    VisibleSet a, b;
    TwoSets() {
        a.addRange(0, 10);
        a.addRange(20, 30);
        a.addLeaf(40);
        b.addRange(5, 25);
        b.addRange(29, 41);
    }
};

TEST(VisibleSet, IntersectionKeepsTheLeavesInBoth) {
    const auto [a, b] = TwoSets{};
    const VisibleSet both = intersection(a, b);
    EXPECT_EQ(both.leaves(), (std::vector<uint32_t>{5, 6, 7, 8, 9, 20, 21, 22, 23, 24, 29, 40}));
    EXPECT_EQ(intersection(b, a), both);
    EXPECT_TRUE(intersection(a, VisibleSet{}).ranges().empty());
    EXPECT_EQ(intersection(a, a), a);
}

TEST(VisibleSet, DifferenceKeepsTheLeavesOfTheFirstNotInTheSecond) {
    const auto [a, b] = TwoSets{};
    EXPECT_EQ(difference(a, b).leaves(), (std::vector<uint32_t>{0, 1, 2, 3, 4, 25, 26, 27, 28}));
    EXPECT_EQ(difference(b, a).leaves(), (std::vector<uint32_t>{10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 30, 31, 32,
                                                                33, 34, 35, 36, 37, 38, 39}));
    EXPECT_EQ(difference(a, VisibleSet{}), a);
    EXPECT_TRUE(difference(a, a).ranges().empty());
    EXPECT_TRUE(difference(VisibleSet{}, a).ranges().empty());
    // Random sets against a per-leaf reference; the result's ranges stay sorted and disjoint.
    std::mt19937 rng(11);
    for (int trial = 0; trial < 500; ++trial) {
        VisibleSet x, y;
        std::vector<char> inX(200, 0), inY(200, 0);
        for (VisibleSet* v : {&x, &y})
            for (uint32_t at = rng() % 8; at < 200; at += 1 + rng() % 12) {
                const uint32_t end = std::min<uint32_t>(200, at + 1 + rng() % 9);
                v->addRange(at, end);
                for (uint32_t l = at; l < end; ++l) (v == &x ? inX : inY)[l] = 1;
                at = end;
            }
        std::vector<uint32_t> expected;
        for (uint32_t l = 0; l < 200; ++l)
            if (inX[l] && !inY[l]) expected.push_back(l);
        const VisibleSet d = difference(x, y);
        ASSERT_EQ(d.leaves(), expected) << "trial " << trial;
        for (size_t r = 1; r < d.ranges().size(); ++r) ASSERT_LT(d.ranges()[r - 1].end, d.ranges()[r].begin);
    }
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

// A deep chain of nested groups (as glTF files nest them) keeps its OBBs near its boxes: fitting
// each parent OBB in axes of its own boxed the children's rotated boxes again at every level, and
// a 3,000-deep chain grew to 1e24, which sized the rounding slack of every culler for that scale
// (nothing could be culled any more).
TEST(HierarchyBuilder, DeepChainsKeepTheirObbsNearTheirBoxes) {
    HierarchyBuilder b;
    int32_t g = b.addGroup(HierarchyBuilder::kNoParent);
    for (int level = 0; level < 3000; ++level) {
        // Leaves in a slanted tube, each a little rotated, so that principal axes wander.
        const float t = float(level) * 0.05f;
        const std::vector<glm::vec3> pts{{0.3f * std::sin(t * 7), 0.3f * std::cos(t * 5), -t},
                                         {0.1f + 0.3f * std::sin(t * 3), 0.2f, 0.1f - t},
                                         {0.2f, 0.1f + 0.3f * std::cos(t * 11), 0.05f - t}};
        b.addLeaf(g, pts, 1);
        g = b.addGroup(g);
    }
    const CullHierarchy h = b.build();
    ASSERT_FALSE(h.validate()) << *h.validate();
    const glm::vec3 extent = h.aabb[0].extent();
    const float diagonal = glm::length(extent);
    for (int a = 0; a < 3; ++a) EXPECT_LE(h.obb[0].half[a], diagonal) << "axis " << a;
    float boxBound = 0;
    for (int a = 0; a < 3; ++a) boxBound = std::max({boxBound, std::fabs(h.aabb[0].min[a]), std::fabs(h.aabb[0].max[a])});
    EXPECT_LE(h.coordinateBound, 2 * boxBound);
}

// Random trees given depth-first (leaves from points and from boxes, empty groups, a NaN leaf,
// a wide node) come out of both builders the same, bit for bit.
TEST(DepthFirstHierarchyBuilder, MatchesHierarchyBuilderBitForBit) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-50.0f, 50.0f);
    for (int trial = 0; trial < 20; ++trial) {
        SCOPED_TRACE(trial);
        HierarchyBuilder reference;
        DepthFirstHierarchyBuilder direct;
        std::vector<int32_t> path{reference.addGroup(HierarchyBuilder::kNoParent, 7)};
        ASSERT_EQ(direct.addGroup(DepthFirstHierarchyBuilder::kNoParent, 7), path.back());
        for (int i = 0; i < 400; ++i) {
            path.resize(1 + rng() % path.size());  // climb to a random ancestor of the last node
            const int32_t parent = path.back();
            const uint32_t payload = rng();
            const int kind = static_cast<int>(rng() % 8);
            int32_t a = 0, b = 0;
            if (kind <= 1) {
                a = reference.addGroup(parent, payload);
                b = direct.addGroup(parent, payload);
                path.push_back(a);
            } else if (kind == 2 || (kind == 7 && trial % 4)) {
                const glm::vec3 lo(u(rng), u(rng), u(rng));
                const Aabb box{lo, lo + glm::vec3(1.0f + std::fabs(u(rng)))};
                a = reference.addLeafBox(parent, box, payload % 100, payload);
                b = direct.addLeafVolumes(parent, box, obbFromAabb(box), sphereAround(box), payload % 100, payload);
            } else {
                std::vector<glm::vec3> pts(3 + rng() % 5);
                for (auto& p : pts) p = glm::vec3(u(rng), u(rng), u(rng) * 0.2f);
                if (kind == 7) pts[0].x = std::numeric_limits<float>::quiet_NaN();
                a = reference.addLeaf(parent, pts, payload % 100, payload);
                b = direct.addLeaf(parent, pts, payload % 100, payload);
            }
            ASSERT_EQ(a, b) << "handles are depth-first positions in both";
        }
        const CullHierarchy x = reference.build(), y = direct.build();
        if (trial % 4) ASSERT_FALSE(x.validate()) << *x.validate();  // (NaN volumes fail containment)
        EXPECT_EQ(direct.size(), 0u) << "build() empties the builder";
        test::expectBitIdentical(x, y);
    }
}

TEST(DepthFirstHierarchyBuilder, RefusesNodesOutOfDepthFirstOrder) {
    DepthFirstHierarchyBuilder b;
    const int32_t root = b.addGroup(DepthFirstHierarchyBuilder::kNoParent);
    const int32_t g1 = b.addGroup(root);
    b.addLeafBox(g1, Aabb{{0, 0, 0}, {1, 1, 1}}, 1);
    b.addGroup(root);  // closes g1
    EXPECT_THROW(b.addLeafBox(g1, Aabb{{0, 0, 0}, {1, 1, 1}}, 1), std::logic_error);
    EXPECT_THROW(b.addGroup(DepthFirstHierarchyBuilder::kNoParent), std::logic_error) << "a second root";
}

}  // namespace
}  // namespace vfc
