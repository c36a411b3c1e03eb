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

// A node with more children than the bottom-up pass copies corners for (its OBB fits walk them
// again) gets the OBB the copying fit gives, and encloses its children.
TEST(DepthFirstHierarchyBuilder, AWideNodesVolumesEncloseItsChildren) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> u(-500.0f, 500.0f);
    DepthFirstHierarchyBuilder b;
    b.addGroup(DepthFirstHierarchyBuilder::kNoParent);
    std::vector<glm::vec3> corners;
    // First a large turned box around all the others: the box in its axes is the smallest.
    const float c = std::cos(0.5f), s = std::sin(0.5f);
    const Obb big{glm::vec3(0.0f), glm::mat3(glm::vec3(c, 0, -s), glm::vec3(0, 1, 0), glm::vec3(s, 0, c)), glm::vec3(800, 60, 800)};
    b.addLeafVolumes(0, aabbAround(big), big, sphereAround(big), 1);
    for (int k = 0; k < 8; ++k) corners.push_back(big.corner(k));
    for (int i = 0; i < 5000; ++i) {
        const glm::vec3 p(u(rng), u(rng) * 0.1f, u(rng));
        const std::vector<glm::vec3> pts{p, p + glm::vec3(1, 0, 0), p + glm::vec3(0, 1, 0.5f)};
        const Obb o = obbFromPoints(pts);
        b.addLeafVolumes(0, aabbFromPoints(pts), o, sphereFromPoints(pts), 1);
        for (int k = 0; k < 8; ++k) corners.push_back(o.corner(k));
    }
    const CullHierarchy h = b.build();
    ASSERT_FALSE(h.validate()) << *h.validate();
    // The smallest of the three candidates the pass considers, fitted to a copy of the corners.
    Obb expected = obbFromPoints(corners);
    const Obb boxed = obbFromAabb(aabbFromPoints(corners));
    if (boxed.half.x * boxed.half.y * boxed.half.z < expected.half.x * expected.half.y * expected.half.z) expected = boxed;
    const Obb& largest = *std::max_element(h.obb.begin() + 1, h.obb.end(), [](const Obb& x, const Obb& y) {
        return x.half.x * x.half.y * x.half.z < y.half.x * y.half.y * y.half.z;
    });
    const Obb own = obbFromPointsWithAxes(corners, largest.axes);
    if (own.half.x * own.half.y * own.half.z < expected.half.x * expected.half.y * expected.half.z) expected = own;
    EXPECT_EQ(test::bytesOf(std::vector<Obb>{h.obb[0]}), test::bytesOf(std::vector<Obb>{expected}));
}

// A subtree built on its own and appended under a node at depth 2 is the tree built in one go.
TEST(DepthFirstHierarchyBuilder, AnAppendedSubtreeIsTheSameAsOneAddedNodeByNode) {
    auto box = [](float x) { return Aabb{{x, 0, 0}, {x + 1, 1, 1}}; };
    auto addSubtree = [&](DepthFirstHierarchyBuilder& b, int32_t parent) {
        const int32_t s = b.addGroup(parent, 50);
        b.addLeafBox(s, box(10), 3, 51);
        const int32_t t = b.addGroup(s, 52);
        b.addLeafBox(t, box(12), 4, 53);
        b.addLeafBox(t, box(14), 5, 54);
        return t;  // the subtree's last open group
    };
    DepthFirstHierarchyBuilder direct, spliced, sub;
    for (DepthFirstHierarchyBuilder* b : {&direct, &spliced}) {
        const int32_t root = b->addGroup(DepthFirstHierarchyBuilder::kNoParent, 1);
        b->addLeafBox(root, box(0), 1, 2);
        b->addGroup(b->addGroup(root, 3), 4);  // depth 2
    }
    const int32_t lastDirect = addSubtree(direct, 3);
    addSubtree(sub, DepthFirstHierarchyBuilder::kNoParent);
    spliced.appendSubtree(3, std::move(sub));
    EXPECT_EQ(sub.size(), 0u);
    // The subtree's open path carries over: both take a leaf under its last group, then the root's.
    direct.addLeafBox(lastDirect, box(16), 6, 55), spliced.addLeafBox(lastDirect, box(16), 6, 55);
    direct.addLeafBox(0, box(18), 7, 56), spliced.addLeafBox(0, box(18), 7, 56);
    const CullHierarchy x = direct.build(), y = spliced.build();
    ASSERT_FALSE(x.validate()) << *x.validate();
    EXPECT_EQ(x.maxDepth, 5);
    test::expectBitIdentical(x, y);
}

TEST(DepthFirstHierarchyBuilder, RefusesNodesOutOfDepthFirstOrder) {
    DepthFirstHierarchyBuilder b;
    const int32_t root = b.addGroup(DepthFirstHierarchyBuilder::kNoParent);
    const int32_t g1 = b.addGroup(root);
    b.addLeafBox(g1, Aabb{{0, 0, 0}, {1, 1, 1}}, 1);
    b.addGroup(root);  // closes g1
    EXPECT_THROW(b.addLeafBox(g1, Aabb{{0, 0, 0}, {1, 1, 1}}, 1), std::logic_error);
    EXPECT_THROW(b.addGroup(DepthFirstHierarchyBuilder::kNoParent), std::logic_error) << "a second root";
    EXPECT_NO_THROW(b.addLeafBox(root, Aabb{{0, 0, 0}, {1, 1, 1}}, 1)) << "a refused node leaves the builder usable";
    EXPECT_FALSE(b.build().validate());
}

}  // namespace
}  // namespace vfc
