// frontier-aabb's translation sweep (cull/translation_sweep.h) on its own: along pure
// translations, small steps and jumps across the scene, with the far plane changing too (the
// side planes' normals come from the near corners, so another near distance is another frustum
// to the sweep), every leaf's verdict is the exact one up to the rounding margin: never OUTSIDE when the
// exact reference says otherwise, and OUTSIDE whenever the box is outside a plane by more than
// its key's rounding to float. Its ranges are the leaves it calls visible; empty and non-finite leaves are never culled;
// a frame with other plane normals is not one it follows.
#include "cull/translation_sweep.h"
#include "cull_test_support.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>

namespace vfc::test {
namespace {

// The least signed distance of a box to one exact plane (outside when > 0), in double.
double leastDistance(const Aabb& b, const glm::dvec4& plane) {
    const glm::dvec3 lo(b.min), hi(b.max), n(plane);
    const glm::dvec3 c = (lo + hi) * 0.5, e = (hi - lo) * 0.5;
    return glm::dot(n, c) - glm::dot(glm::abs(n), e) + plane.w;
}

// `built` is the frame the sweep was built on: a key's float rounding scales with the distances
// of that frame and of this one.
void expectExact(const CullHierarchy& h, TranslationSweep& sweep, const Frustum& built, const Frustum& f, size_t frame) {
    VisibleSet fromFlags;
    for (uint32_t leaf = 0; leaf < h.leafCount(); ++leaf) {
        const uint32_t node = h.leafNode[leaf];
        const Aabb& b = h.aabb[node];
        const bool usable = !b.empty() && isFinite(b);
        if (!sweep.outside(leaf)) fromFlags.addLeaf(leaf);
        if (!usable) {
            ASSERT_FALSE(sweep.outside(leaf)) << "frame " << frame << ": an empty or non-finite leaf culled";
            continue;
        }
        if (sweep.outside(leaf)) {
            ASSERT_EQ(exactFor(0, f, h, node), Classification::Outside)
                << "frame " << frame << ": leaf " << leaf << " culled, exactly not outside";
        } else {
            for (int p = 0; p < kPlaneCount; ++p) {
                // The key is kept in float, rounded down: a few ulps of the distances involved.
                const double rounding = 4.0 * FLT_EPSILON *
                                        (4.0 * h.coordinateBound + std::fabs(built.exactPlanes[p].w) + std::fabs(f.exactPlanes[p].w));
                ASSERT_LE(leastDistance(b, f.exactPlanes[p]), rounding)
                    << "frame " << frame << ": leaf " << leaf << " drawn, outside plane " << p;
            }
        }
    }
    VisibleSet ranges;
    for (const LeafRange& r : sweep.visibleRanges()) ranges.addRange(r.begin, r.end);
    ASSERT_EQ(ranges, fromFlags) << "frame " << frame << ": the ranges are not the leaves it calls visible";
    ASSERT_EQ(ranges.ranges().size(), sweep.visibleRanges().size()) << "ranges that touch";
}

TEST(TranslationSweep, EveryVerdictIsExactAlongPureTranslations) {
    Rng rng(53);
    CullHierarchy h = randomTree(rng, 1500);
    // A few empty and non-finite leaves among them: never culled, wherever the planes are.
    for (uint32_t leaf : {3u, 400u, 999u}) h.aabb[h.leafNode[leaf]] = Aabb{};
    h.aabb[h.leafNode[700]].max.x = std::numeric_limits<float>::infinity();
    CameraPose pose;
    pose.position = glm::dvec3(0, 0, 80);
    pose.orientation = glm::angleAxis(0.7, glm::normalize(glm::dvec3(1, 2, 3)));
    TranslationSweep sweep;
    Frustum built;
    uint64_t crossings = 0, frames = 0;
    for (int segment = 0; segment < 40; ++segment) {
        // Steps from sub-millimetre to jumps across the whole scene, and other far distances
        // (the same normals: only the far plane's offset moves).
        const glm::dvec3 step = rng.unitVector() * rng.logUniform(1e-4, 60.0);
        const Projection proj = Projection::perspective(glm::radians(60.0), 16.0 / 9.0, 0.3, rng.uniform(50, 400));
        for (int s = 0; s < 25; ++s, ++frames) {
            pose.position += step;
            if (glm::length(pose.position) > 150) pose.position *= 0.5;
            const Frustum f = mustMakeFrustum(pose, proj, h.coordinateBound);
            if (!sweep.built()) {
                sweep.build(h, f);
                built = f;
            } else {
                ASSERT_TRUE(sweep.follows(f)) << "a pure translation changed the normals";
                const SweepCounts c = sweep.advance(f);
                crossings += c.crossedOut + c.crossedIn;
            }
            expectExact(h, sweep, built, f, frames);
        }
    }
    EXPECT_GT(crossings, frames) << "the path must move leaves across the planes";
    EXPECT_GT(sweep.outsideLeaves(), 0u);
}

// A key past the float range (a box 1e39 behind the eye) is kept as FLT_MAX, not rounded up to
// infinity: infinity stayed above every threshold, and the box stayed culled once the eye had come
// back in front of it (a review found it).
TEST(TranslationSweep, DistancesPastTheFloatRangeAreNotCulledForGood) {
    HierarchyBuilder b;
    b.addLeafBox(b.addGroup(HierarchyBuilder::kNoParent), Aabb{glm::vec3(-1), glm::vec3(1)}, 12);
    const CullHierarchy h = b.build();
    const Projection proj = Projection::perspective(1.0, 1.0, 0.1, 1000);
    CameraPose pose;
    pose.position = glm::dvec3(0, 0, -1e39);  // looking down -z: the box is 1e39 behind the eye
    TranslationSweep sweep;
    sweep.build(h, mustMakeFrustum(pose, proj, h.coordinateBound));
    EXPECT_TRUE(sweep.outside(0));
    pose.position = glm::dvec3(0, 0, 10);  // the box 10 in front of it
    const Frustum f = mustMakeFrustum(pose, proj, h.coordinateBound);
    ASSERT_TRUE(sweep.follows(f));
    sweep.advance(f);
    EXPECT_EQ(exactFor(0, f, h, h.leafNode[0]), Classification::Inside);
    EXPECT_FALSE(sweep.outside(0));
}

// Another orientation, however slightly turned, is a frame the lists were not built for.
TEST(TranslationSweep, FollowsOnlyFramesWithItsNormals) {
    Rng rng(59);
    const CullHierarchy h = randomTree(rng, 300);
    CameraPose pose;
    pose.position = glm::dvec3(0, 0, 80);
    const Projection proj = Projection::perspective(glm::radians(60.0), 16.0 / 9.0, 0.1, 300);
    TranslationSweep sweep;
    EXPECT_FALSE(sweep.follows(mustMakeFrustum(pose, proj, h.coordinateBound)));
    sweep.build(h, mustMakeFrustum(pose, proj, h.coordinateBound));
    pose.position += glm::dvec3(5, -3, 2);
    EXPECT_TRUE(sweep.follows(mustMakeFrustum(pose, proj, h.coordinateBound)));
    pose.orientation = pose.orientation * glm::angleAxis(1e-9, glm::dvec3(0, 1, 0));
    EXPECT_FALSE(sweep.follows(mustMakeFrustum(pose, proj, h.coordinateBound)));
    sweep.clear();
    EXPECT_FALSE(sweep.built());
}

// A hierarchy with no leaf that can be culled (all empty), and one with a single leaf.
TEST(TranslationSweep, DegenerateHierarchies) {
    CameraPose pose;
    pose.position = glm::dvec3(0, 0, 10);
    const Projection proj = Projection::perspective(glm::radians(60.0), 1.0, 0.1, 100);
    HierarchyBuilder b;
    const int32_t root = b.addGroup(HierarchyBuilder::kNoParent);
    b.addGroup(root);
    b.addGroup(root);
    const CullHierarchy empty = b.build();
    TranslationSweep sweep;
    sweep.build(empty, mustMakeFrustum(pose, proj, std::max(empty.coordinateBound, 1.0f)));
    for (uint32_t leaf = 0; leaf < empty.leafCount(); ++leaf) EXPECT_FALSE(sweep.outside(leaf));
    HierarchyBuilder one;
    one.addLeaf(one.addGroup(HierarchyBuilder::kNoParent), std::vector<glm::vec3>{{0, 0, 0}, {1, 1, 1}}, 12);
    const CullHierarchy single = one.build();
    sweep.build(single, mustMakeFrustum(pose, proj, single.coordinateBound));
    ASSERT_EQ(single.leafCount(), 1u);
    EXPECT_FALSE(sweep.outside(0));
    pose.position = glm::dvec3(0, 0, -50);  // the box is now behind the eye
    const Frustum behind = mustMakeFrustum(pose, proj, single.coordinateBound);
    ASSERT_TRUE(sweep.follows(behind));
    sweep.advance(behind);
    EXPECT_TRUE(sweep.outside(0));
    EXPECT_TRUE(sweep.visibleRanges().empty());
}

}  // namespace
}  // namespace vfc::test
