// The built-in scenes' animation (--animate) and the hierarchy refit that follows it: the joints
// rebuild the kit's own transform chains, every pose's refit hierarchy is valid and holds the
// moved geometry, an AABB from the vertices is the box a fresh fit gives, and only moved subtrees
// change.
#include "scene/builtin_scenes.h"
#include "vfc/scene/hierarchy_builder.h"
#include "vfc/scene/hierarchy_refit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <limits>

namespace vfc {
namespace {

Scene make(std::string_view name) {
    Scene s;
    EXPECT_TRUE(makeBuiltinScene(name, kDefaultSceneSeed, s)) << name;
    return s;
}

// Every world-space vertex a leaf draws, at `transforms`.
std::vector<glm::vec3> leafPoints(const Scene& s, const SceneHierarchy& h, uint32_t leaf,
                                  const std::vector<glm::mat4>& transforms) {
    std::vector<glm::vec3> out;
    for (uint32_t k = h.leafDrawBegin[leaf]; k < h.leafDrawBegin[leaf + 1]; ++k) {
        const DrawItem& d = s.drawItems[h.leafDrawItems[k]];
        const glm::mat4& m = transforms[d.transform];
        for (uint32_t i = 0; i < d.indexCount; ++i)
            out.emplace_back(m * glm::vec4(s.vertices[d.baseVertex + s.indices[d.firstIndex + i]].position, 1.0f));
    }
    return out;
}

bool sameBits(const Aabb& a, const Aabb& b) { return std::memcmp(&a, &b, sizeof(Aabb)) == 0; }

class AnimatedCase : public ::testing::TestWithParam<const char*> {};

TEST_P(AnimatedCase, RobotsForkliftsAndConveyorLoadsMove) {
    const Scene s = make(GetParam());
    ASSERT_FALSE(s.animation.empty());
    const auto problem = s.animation.validate(s.transforms.size());
    EXPECT_FALSE(problem.has_value()) << *problem;
    size_t robotAxes = 0, slides = 0;
    for (const Joint& j : s.animation.joints) {
        robotAxes += j.turn.amplitude > 0.0f;
        slides += j.slide.amplitude > 0.0f;
    }
    EXPECT_GT(robotAxes, 0u);
    EXPECT_EQ(robotAxes % 5, 0u) << "five swinging axes per robot";
    if (std::string_view(GetParam()) != "cell") {
        EXPECT_GT(slides, 0u) << "forklifts and cars on conveyors";
    }
    EXPECT_EQ(s.animation.animatedTransforms().size(), s.animation.joints.size()) << "each joint drives one transform";
}

// With every swing stopped at its rest angle, time 0 puts each part where the kit built it: the
// joint chains are the kit's own (a wrong parent or axis would move parts).
TEST_P(AnimatedCase, AtRestTheJointsRebuildTheKitsTransforms) {
    const Scene s = make(GetParam());
    SceneAnimation rest = s.animation;
    for (Joint& j : rest.joints)
        if (j.turn.wave == JointMotion::Wave::Sine) j.turn.amplitude = 0.0f;
    std::vector<glm::mat4> posed = s.transforms, frames;
    rest.pose(0.0, posed, frames);
    for (size_t t = 0; t < posed.size(); ++t)
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                ASSERT_NEAR(posed[t][c][r], s.transforms[t][c][r], 2e-4f) << "transform " << t;
}

TEST_P(AnimatedCase, RefitHierarchiesAreValidAndHoldTheMovedGeometry) {
    const Scene s = make(GetParam());
    const SceneHierarchy& sh = s.authored;
    const auto moving = s.animation.animatedTransforms();
    HierarchyRefitter refitter(s, sh, moving);
    EXPECT_GT(refitter.movingLeafCount(), 0u);
    std::vector<glm::mat4> transforms = s.transforms, frames;
    CullHierarchy h = sh.bvh, arvo = sh.bvh;
    for (const double t : {0.0, 0.7, 3.1, 17.0, 123.4}) {
        s.animation.pose(t, transforms, frames);
        const auto changed = refitter.refit(transforms, h);
        RefitVolumes boxOnly;
        boxOnly.obb = boxOnly.sphere = false;
        boxOnly.aabbMethod = AabbRefit::LocalBox;
        refitter.refit(transforms, arvo, boxOnly);
        const auto error = h.validate();
        ASSERT_FALSE(error.has_value()) << "t = " << t << ": " << *error;
        std::vector<uint8_t> isChanged(h.nodeCount(), 0);
        for (const uint32_t i : changed) isChanged[i] = 1;
        EXPECT_TRUE(std::is_sorted(changed.begin(), changed.end()));
        for (uint32_t l = 0; l < h.leafCount(); ++l) {
            const uint32_t node = h.leafNode[l];
            const auto points = leafPoints(s, sh, l, transforms);
            if (!isChanged[node]) {
                ASSERT_TRUE(sameBits(h.aabb[node], sh.bvh.aabb[node])) << "a leaf that did not move keeps its box";
                continue;
            }
            // As tight as a fresh fit, bit for bit: the same vertices through the same expression.
            ASSERT_TRUE(sameBits(h.aabb[node], aabbFromPoints(points))) << "leaf " << l << " t = " << t;
            ASSERT_TRUE(contains(arvo.aabb[node], h.aabb[node], 1e-6f)) << "the transformed local box holds the tight one";
            for (const glm::vec3& p : points) {
                ASSERT_TRUE(contains(h.obb[node], p, 1e-6f)) << "leaf " << l << " t = " << t;
                ASSERT_TRUE(contains(h.sphere[node], p, 1e-6f)) << "leaf " << l << " t = " << t;
            }
        }
        // Every ancestor of a moved leaf is listed (a culler keeps the others' caches).
        for (uint32_t i = 1; i < h.nodeCount(); ++i)
            if (isChanged[i]) {
                EXPECT_TRUE(isChanged[static_cast<uint32_t>(h.parent[i])]) << "node " << i;
            }
        // Frusta made with the hierarchy's bound cover every volume, of every kind.
        auto reach = [](const Aabb& b) {
            return std::max({std::fabs(b.min.x), std::fabs(b.min.y), std::fabs(b.min.z), std::fabs(b.max.x),
                             std::fabs(b.max.y), std::fabs(b.max.z)});
        };
        for (uint32_t i = 0; i < h.nodeCount(); ++i) {
            if (h.aabb[i].empty()) continue;
            EXPECT_LE(reach(h.aabb[i]), h.coordinateBound) << "node " << i;
            EXPECT_LE(reach(aabbAround(h.obb[i])), h.coordinateBound) << "node " << i;
            EXPECT_LE(reach(aabbAround(h.sphere[i])), h.coordinateBound) << "node " << i;
        }
    }
}

// Refit to the transforms the scene was built with gives the built boxes back, bit for bit.
TEST_P(AnimatedCase, RefitAtRestGivesTheBuiltBoxes) {
    const Scene s = make(GetParam());
    HierarchyRefitter refitter(s, s.authored, s.animation.animatedTransforms());
    CullHierarchy h = s.authored.bvh;
    std::vector<glm::mat4> frames, moved = s.transforms;
    s.animation.pose(5.0, moved, frames);
    refitter.refit(moved, h);
    refitter.refit(s.transforms, h);
    for (uint32_t i = 0; i < h.nodeCount(); ++i) ASSERT_TRUE(sameBits(h.aabb[i], s.authored.bvh.aabb[i])) << "node " << i;
}

INSTANTIATE_TEST_SUITE_P(FactoryCases, AnimatedCase, ::testing::Values("factory", "cell", "shopfloor"),
                         [](const auto& info) { return std::string(info.param); });

// A moving part with a vertex that is not a number: its leaf's volumes stay NaN after every refit
// (never culled, as the builder makes them), and so do its ancestors'; NaN also reads as "empty",
// which must not turn it into a volume that adds nothing.
TEST(HierarchyRefit, AMovingPartWithANaNVertexStaysNeverCulled) {
    Scene s;
    for (int i = 0; i < 8; ++i)
        s.vertices.push_back(Vertex{glm::vec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1), {0, 0, 1}, {0, 0}});
    s.vertices[3].position.y = std::numeric_limits<float>::quiet_NaN();
    s.indices = {0, 1, 3, 0, 3, 2, 4, 5, 7, 4, 7, 6};
    s.transforms = {glm::mat4(1.0f), glm::mat4(1.0f)};
    s.drawItems = {DrawItem{0, 12, 0, 0, 0}, DrawItem{6, 6, 0, 0, 1}};  // the second never reads vertex 3
    HierarchyBuilder b;
    const int32_t root = b.addGroup(HierarchyBuilder::kNoParent);
    const int32_t group = b.addGroup(root);
    for (uint32_t item = 0; item < 2; ++item) {
        std::vector<glm::vec3> points;
        const DrawItem& d = s.drawItems[item];
        for (uint32_t k = 0; k < d.indexCount; ++k) points.push_back(s.vertices[s.indices[d.firstIndex + k]].position);
        b.addLeaf(item == 0 ? group : root, points, d.indexCount / 3, item);
    }
    s.authored.bvh = b.build();
    s.authored.leafDrawBegin = {0, 1, 2};
    s.authored.leafDrawItems = {0, 1};
    Joint slide;
    slide.slide = JointMotion{JointMotion::Wave::Sine, 0.0f, 5.0f, 1.0f, 0.0f};
    slide.transform = 0;
    s.animation.joints.push_back(slide);
    ASSERT_FALSE(isFinite(s.authored.bvh.aabb[0])) << "the builder poisons the root";
    for (const AabbRefit method : {AabbRefit::Vertices, AabbRefit::LocalBox}) {
        HierarchyRefitter refitter(s, s.authored, s.animation.animatedTransforms());
        CullHierarchy h = s.authored.bvh;
        std::vector<glm::mat4> transforms = s.transforms, frames;
        RefitVolumes v;
        v.aabbMethod = method;
        s.animation.pose(1.0, transforms, frames);
        refitter.refit(transforms, h, v);
        const uint32_t leaf = h.leafNode[0];
        for (const uint32_t node : {leaf, static_cast<uint32_t>(h.parent[leaf]), 0u}) {
            EXPECT_FALSE(isFinite(h.aabb[node])) << "node " << node;
            EXPECT_FALSE(isFinite(h.obb[node])) << "node " << node;
            EXPECT_FALSE(isFinite(h.sphere[node])) << "node " << node;
        }
        EXPECT_TRUE(isFinite(h.aabb[h.leafNode[1]])) << "the other part is unaffected";
    }
}

TEST(Animation, TheCityHasNothingToAnimate) { EXPECT_TRUE(make("city").animation.empty()); }

TEST(JointMotion, SineAndSawtooth) {
    JointMotion sine{JointMotion::Wave::Sine, 1.0f, 2.0f, 1.0f, 0.0f};
    EXPECT_DOUBLE_EQ(sine.at(0.0), 1.0);
    EXPECT_NEAR(sine.at(M_PI / 2), 3.0, 1e-9);
    JointMotion saw{JointMotion::Wave::Sawtooth, 10.0f, 4.0f, float(2 * M_PI), 0.0f};
    EXPECT_NEAR(saw.at(0.25), 11.0, 1e-6);
    EXPECT_NEAR(saw.at(1.75), 13.0, 1e-5) << "wraps back to the start every period";
    EXPECT_GE(saw.at(-0.25), 10.0) << "never before the start, also at negative times";
}

TEST(SceneAnimationValidate, NamesTheFirstBadJoint) {
    SceneAnimation a;
    a.joints.resize(2);
    a.joints[1].parent = 1;
    EXPECT_EQ(a.validate(4).value_or(""), "joint 1: its parent does not come before it");
    a.joints[1].parent = 0;
    a.joints[0].transform = 4;
    EXPECT_EQ(a.validate(4).value_or(""), "joint 0: transform out of range");
    a.joints[0].transform = a.joints[1].transform = 2;
    EXPECT_EQ(a.validate(4).value_or(""), "joint 1: a second joint writes transform 2");
    a.joints[1].transform = 3;
    EXPECT_FALSE(a.validate(4).has_value());
}

}  // namespace
}  // namespace vfc
