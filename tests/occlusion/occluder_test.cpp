// Every occluder is exact: along a walk through the factory, behind several frustum cullers, its
// frames are byte-identical to those of `--occlusion none`, and it never removes a leaf that owns
// a pixel of the item-id oracle's frame. Also across a resize, a hierarchy switch and a minimised
// (zero-area) view between frames, and with the factory's objects moving (--animate); and it
// does remove what is hidden.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <memory>

#include "camera/path_generator.h"
#include "occlusion/chc_occluder.h"
#include "occlusion/occluder.h"
#include "occlusion/occluder_registry.h"
#include "occlusion/screen_box.h"
#include "scene/builtin_scenes.h"
#include "scene/gltf/bvh_builder.h"
#include "scene/test_scene.h"
#include "occlusion_rig.h"
#include "vfc/cull/registry.h"
#include "vfc/math/frustum.h"
#include "vfc/scene/scene_motion.h"

namespace vfc::test {
namespace {

Scene factory() {
    Scene s;
    EXPECT_TRUE(makeBuiltinScene("factory", kDefaultSceneSeed, s));
    return s;
}

// The factory with a second, different hierarchy in `rebuilt` (built-in scenes leave it empty):
// a BVH over its draw items, each bounded by its authored leaf's volumes, so that switching
// hierarchies between frames switches to other leaves over the same geometry.
Scene factoryWithRebuiltHierarchy() {
    Scene s = factory();
    const SceneHierarchy& a = s.authored;
    std::vector<BvhItem> items;
    for (uint32_t leaf = 0; leaf < a.bvh.leafCount(); ++leaf) {
        const uint32_t node = a.bvh.leafNode[leaf];
        for (uint32_t k = a.leafDrawBegin[leaf]; k < a.leafDrawBegin[leaf + 1]; ++k) {
            const uint32_t item = a.leafDrawItems[k];
            items.push_back({a.bvh.aabb[node], a.bvh.obb[node], a.bvh.sphere[node], s.drawItems[item].indexCount / 3, item});
        }
    }
    s.rebuilt = buildItemBvh(std::move(items));
    return s;
}

std::vector<CameraPose> walk(const Scene& scene, int frames) {
    const Aabb& root = scene.authored.bvh.aabb[0];
    PathRequest r;
    r.sceneMin = glm::dvec3(root.min);
    r.sceneMax = glm::dvec3(root.max);
    r.frames = frames;
    r.seed = 4;
    r.start = scene.viewpoints[0].pose;
    std::vector<CameraPose> poses;
    for (const Keyframe& k : generatePath(NavigationKind::General, r).keys) poses.push_back(k.pose);
    return poses;
}

// Every frame byte-identical to none's, every oracle leaf kept, and hidden leaves removed.
TEST(Occluders, ArePixelIdenticalToNoneAndKeepEveryOracleLeafAlongAFactoryWalk) {
    Rig rig(factory());
    const SceneHierarchy& h = rig.scene.authored;
    const auto poses = walk(rig.scene, 16);
    std::vector<Image> reference;
    std::vector<std::vector<uint32_t>> oracle;
    {
        auto none = rig.occluder("none");
        auto all = culler("none", h);
        VisibleSet drawn, frustum;
        for (const CameraPose& pose : poses) {
            reference.push_back(rig.frame(h, pose, kWidth, kHeight, *all, *none, drawn, frustum));
            oracle.push_back(rig.oracle(h, pose, kWidth, kHeight));
        }
    }
    for (const std::string& occluderSpec : allOccluderSpecs()) {
        for (const char* cullerSpec :
             {"none", "clip-aabb", "vfc-aabb:all", "simd-aabb", "vfc-sphere:all", "vfc-obb:pc,mask", "vfc-aabb:tr"}) {
            auto occluder = rig.occluder(occluderSpec);
            auto c = culler(cullerSpec, h);
            uint64_t removed = 0, drawnLeaves = 0, oracleLeaves = 0, seededFrames = 0;
            VisibleSet drawn, frustum;
            for (size_t f = 0; f < poses.size(); ++f) {
                OcclusionStats stats;
                const Image image = rig.frame(h, poses[f], kWidth, kHeight, *c, *occluder, drawn, frustum, &stats);
                ASSERT_TRUE(image.rgba == reference[f].rgba)
                    << occluderSpec << " behind " << cullerSpec << " changes pixels of frame " << f;
                for (const uint32_t leaf : oracle[f])
                    ASSERT_TRUE(drawn.contains(leaf)) << occluderSpec << " behind " << cullerSpec << " frame " << f
                                                      << " culls leaf " << leaf << ", which owns pixels";
                EXPECT_EQ(stats.leavesRemoved, frustum.leafCount() - drawn.leafCount());
                // hiz's depth holds every leaf it kept (the second phase adds what the first did
                // not draw), so the leaves owning its pixels are exactly the oracle's: a wrong id,
                // a misplaced rectangle of the second phase's ids or a stale owner shows here.
                if (occluderSpec.rfind("hiz", 0) == 0)
                    EXPECT_EQ(stats.pixelOwners, oracle[f].size())
                        << occluderSpec << " behind " << cullerSpec << " frame " << f;
                removed += stats.leavesRemoved;
                seededFrames += rig.seeded;
                drawnLeaves += drawn.leafCount();
                oracleLeaves += oracle[f].size();
            }
            // Every occluder but none seeds every frame here: each draws a depth pass (hiz's first
            // frame its largest leaves).
            EXPECT_EQ(seededFrames, occluderSpec == "none" ? 0u : poses.size()) << occluderSpec << " behind " << cullerSpec;
            if (occluderSpec == "none") {
                EXPECT_EQ(removed, 0u);
            } else if (std::string(cullerSpec) == "none") {
                // Without a frustum culler boxes behind the eye or off the image stay (they cannot
                // be bounded on the image); the ones in view are still judged.
                EXPECT_GT(removed, 0u) << occluderSpec;
            } else {
                // Shelves hide much of the hall: an occluder that removes little is not working.
                EXPECT_GT(removed, drawnLeaves / 3) << occluderSpec << " behind " << cullerSpec;
                std::cout << occluderSpec << " behind " << cullerSpec << ", " << poses.size() << " frames: drawn "
                          << drawnLeaves << " leaves, removed " << removed << ", oracle-visible " << oracleLeaves
                          << "\n";
            }
        }
    }
}

// A regression: from the second pose of a 12-frame walk a workbench part 107 m away owns one
// pixel through a fragment snapped onto a centre just outside its box's outline, with a depth
// in front of the box's faces' planes there; hiz:cpu's texel test used those planes and hid it.
TEST(Occluders, KeepAFarPartThatOwnsOnePixelNearItsOutline) {
    Rig rig(factory());
    const SceneHierarchy& h = rig.scene.authored;
    const CameraPose pose = walk(rig.scene, 12)[1];
    auto none = rig.occluder("none");
    auto all = culler("none", h);
    VisibleSet drawn, frustum;
    const Image reference = rig.frame(h, pose, kWidth, kHeight, *all, *none, drawn, frustum);
    const auto oracle = rig.oracle(h, pose, kWidth, kHeight);
    // The premise, on llvmpipe: the part (leaf 1853) owns a pixel. Elsewhere this proves less.
    EXPECT_TRUE(std::binary_search(oracle.begin(), oracle.end(), 1853u)) << "the far part owns no pixel here";
    for (const std::string& spec : allOccluderSpecs()) {
        auto occluder = rig.occluder(spec);
        // Several frames at the pose: the occluders' own depth (last frame's leaves) comes in.
        for (int frame = 0; frame < 6; ++frame) {
            const Image image = rig.frame(h, pose, kWidth, kHeight, *all, *occluder, drawn, frustum);
            EXPECT_TRUE(image.rgba == reference.rgba) << spec << " frame " << frame;
            for (const uint32_t leaf : oracle)
                EXPECT_TRUE(drawn.contains(leaf)) << spec << " frame " << frame << " culls leaf " << leaf;
        }
    }
}

uint32_t hiddenLeaf(const SceneHierarchy& h) {
    for (uint32_t leaf = 0; leaf < h.bvh.leafCount(); ++leaf)
        if (h.leafDrawItems[h.leafDrawBegin[leaf]] == OccludedBoxes::hiddenDrawItem) return leaf;
    ADD_FAILURE() << "no leaf draws the hidden box";
    return 0;
}

// hiz's first frame has no history: its occluders are the leaves that cover the most pixels, here
// the front box, so the hidden box goes from the first frame on, and again after invalidate().
TEST(Occluders, HizRemovesTheHiddenBoxFromTheFirstFrameOn) {
    Rig rig(makeOccludedBoxesScene());
    const SceneHierarchy& h = rig.scene.authored;
    const uint32_t hidden = hiddenLeaf(h);
    for (const char* spec : {"hiz", "hiz:cpu", "hiz:gpu"}) {
        auto occluder = rig.occluder(spec);
        auto c = culler("simd-aabb", h);
        VisibleSet drawn, frustum;
        (void)rig.frame(h, rig.scene.viewpoints[0].pose, kWidth, kHeight, *c, *occluder, drawn, frustum);
        EXPECT_FALSE(drawn.contains(hidden)) << spec << ": the first frame's largest leaf hides it";
        OcclusionStats stats;
        (void)rig.frame(h, rig.scene.viewpoints[0].pose, kWidth, kHeight, *c, *occluder, drawn, frustum, &stats);
        EXPECT_FALSE(drawn.contains(hidden)) << spec;
        EXPECT_EQ(stats.leavesRemoved, 1u) << spec;
        EXPECT_GT(stats.occluderLeaves, 0u) << spec;
        EXPECT_GT(stats.nodesTested, 0u) << spec;
        EXPECT_EQ(stats.pixelOwners, 1u) << spec << ": the front box owns every pixel drawn";
        // Invalidated, it starts over, from the largest leaves again.
        occluder->invalidate();
        (void)rig.frame(h, rig.scene.viewpoints[0].pose, kWidth, kHeight, *c, *occluder, drawn, frustum, &stats);
        EXPECT_FALSE(drawn.contains(hidden)) << spec;
        EXPECT_EQ(stats.occluderLeaves, 2u) << spec << ": both boxes in the frustum are drawn as occluders";
        EXPECT_EQ(stats.pixelOwners, 1u) << spec << ": the hidden box, drawn too, owns no pixel";
    }
}

// CHC++ queries what was hidden. On the first frame every node is "previously hidden", so the
// queries of the front and the hidden box go out together, before either is drawn, and both are
// drawn; from then on the front box is drawn before the hidden one is queried, and once the
// hidden box's re-query (after at most 2 x kAssumedVisibleFrames frames) finds it hidden, it stays
// culled.
TEST(Occluders, ChcQueriesTheHiddenBoxAway) {
    Rig rig(makeOccludedBoxesScene());
    const SceneHierarchy& h = rig.scene.authored;
    const uint32_t hidden = hiddenLeaf(h);
    auto occluder = rig.occluder("chc++");
    auto c = culler("simd-aabb", h);
    const uint32_t settle = 2 * ChcOccluder::kAssumedVisibleFrames + 1;
    uint64_t queries = 0;
    for (uint32_t f = 0; f < settle + 10; ++f) {
        VisibleSet drawn, frustum;
        OcclusionStats stats;
        (void)rig.frame(h, rig.scene.viewpoints[0].pose, kWidth, kHeight, *c, *occluder, drawn, frustum, &stats);
        queries += stats.queriesIssued;
        if (f < settle) continue;
        EXPECT_FALSE(drawn.contains(hidden)) << "frame " << f;
        EXPECT_EQ(stats.leavesRemoved, 1u) << "frame " << f;
        EXPECT_GE(stats.nodesOccluded, 1u) << "frame " << f;  // queried every frame: it stays hidden
    }
    EXPECT_GT(queries, settle);
}

// The distance from the eye of viewpoint 0 of the occluded-boxes scenes at which window depth
// (GL's default range) lies `gap` behind that of the front box's face, at z = 1.
double behindTheFrontFace(double gap) {
    const Viewpoint vp = makeOccludedBoxesScene().viewpoints[0];
    const double n = vp.nearDist, f = vp.farDist;
    auto windowDepth = [&](double distance) { return f / (f - n) * (1.0 - n / distance); };
    const double faceDistance = vp.pose.position.z - 1.0;
    const double depth = windowDepth(faceDistance) + gap;
    const double distance = n / (1.0 - depth * (f - n) / f);
    EXPECT_GT(distance - faceDistance, 1e-4) << "the gap must be wider than float rounding of the boxes";
    return distance;
}

// Twice the occluders' margin (2^-19): what a leaf's query, which repeats the leaf's own
// arithmetic, needs behind the wall.
double twiceTheMarginBehindTheFrontFace() { return behindTheFrontFace(2.0 * kOcclusionDepthMargin); }

// Every occluder's frames at `pose` are none's.
void expectFramesOfNone(Rig& rig, const SceneHierarchy& h, const CameraPose& pose) {
    auto none = rig.occluder("none");
    auto all = culler("none", h);
    VisibleSet drawn, frustum;
    const Image reference = rig.frame(h, pose, kWidth, kHeight, *all, *none, drawn, frustum);
    for (const std::string& spec : allOccluderSpecs()) {
        auto occluder = rig.occluder(spec);
        for (int frame = 0; frame < 4; ++frame)
            EXPECT_TRUE(rig.frame(h, pose, kWidth, kHeight, *all, *occluder, drawn, frustum).rgba == reference.rgba)
                << spec << " frame " << frame;
    }
}

// The hidden box just behind the front box's face, twice the margin (its box grown for rounding;
// its triangles a little more). chc++ once queried with 2^-18, which kept it. A leaf is queried
// with its own triangles: as it comes in behind the drawn front box, it is hidden at once; drawn
// on the first frame (queried against the empty depth), chc++:owners drops it the next frame,
// since it owns no pixel, and chc++ once its re-query comes due (against depth that holds its own
// fragments, which its triangles, drawn the same way, cannot be hidden by).
TEST(Occluders, ChcQueriesHideALeafTwiceTheMarginBehindAWall) {
    const Viewpoint vp = makeOccludedBoxesScene().viewpoints[0];
    // The unit box's face there, less its growth for rounding (grownForRounding: 10^-4 of its size
    // and 10^-5 of its largest coordinate, here below 1).
    const auto hiddenCentreZ =
        static_cast<float>(vp.pose.position.z - twiceTheMarginBehindTheFrontFace() - 1.1e-4 - 0.5);
    Rig rig(makeOccludedBoxesScene(hiddenCentreZ));
    const SceneHierarchy& h = rig.scene.authored;
    const uint32_t hidden = hiddenLeaf(h);
    const CameraPose pose = rig.scene.viewpoints[0].pose;
    VisibleSet front, both;
    for (uint32_t leaf = 0; leaf < h.bvh.leafCount(); ++leaf) {
        if (h.leafDrawItems[h.leafDrawBegin[leaf]] == OccludedBoxes::frontDrawItem) front.addLeaf(leaf);
        if (h.leafDrawItems[h.leafDrawBegin[leaf]] != OccludedBoxes::offscreenDrawItem) both.addLeaf(leaf);
    }
    // The front box drawn on the first frame; the hidden one comes in next (as from outside the
    // frustum), so it is queried against the front box's depth.
    for (const char* spec : {"chc++", "chc++:owners"}) {
        auto occluder = rig.occluder(spec);
        EXPECT_TRUE(rig.occludeOnly(h, pose, *occluder, front) == front) << spec;
        for (int frame = 1; frame < 4; ++frame)
            EXPECT_FALSE(rig.occludeOnly(h, pose, *occluder, both).contains(hidden)) << spec << " frame " << frame;
    }
    // Both from the first frame on, where chc++ queries both against the empty depth and draws both.
    // A leaf that came into view is re-queried within kAssumedVisibleFrames frames.
    for (const auto& [spec, settle] :
         {std::pair{"chc++:owners", 1u}, std::pair{"chc++", ChcOccluder::kAssumedVisibleFrames + 2}}) {
        auto occluder = rig.occluder(spec);
        EXPECT_TRUE(rig.occludeOnly(h, pose, *occluder, both).contains(hidden))
            << spec << ": queried against the empty depth";
        for (uint32_t frame = 1; frame < settle + 3; ++frame) {
            const bool drawn = rig.occludeOnly(h, pose, *occluder, both).contains(hidden);
            if (frame >= settle) EXPECT_FALSE(drawn) << spec << " frame " << frame;
        }
    }
    expectFramesOfNone(rig, h, pose);
}

// An inner node of more than kTightBoundLeaves leaves, which is queried with its box (grown for
// rounding), twice its query's shift behind the wall: hidden as it comes into view, as one node.
TEST(Occluders, ChcQueriesASubtreeAwayWithItsBoxTwiceItsShiftBehindAWall) {
    constexpr int kLeaves = ChcOccluder::kTightBoundLeaves + 1;
    const Viewpoint vp = makeOccludedBoxesScene().viewpoints[0];
    // A box query moves the box by the margin and twice the box's depth rounding (queryBox in
    // chc_occluder.cpp); the group lies twice that behind the wall. Its box is 1 x 0.2 x 0.2
    // units: grownForRounding adds 0.2 * 10^-4 + 10^-5 in z.
    const auto groupFaceAt = [&](double gap) {
        return static_cast<float>(vp.pose.position.z - behindTheFrontFace(gap) - 3e-5);
    };
    const float near = groupFaceAt(2.0 * kOcclusionDepthMargin);
    const Aabb groupBox{{-0.5f, -0.1f, near - 0.2f}, {0.5f, 0.1f, near}};
    const Projection projection = Projection::perspective(vp.fovY, double(kWidth) / kHeight, vp.nearDist, vp.farDist);
    const glm::dmat4 viewProjection(glm::mat4(projection.matrix() * vp.pose.viewMatrix()));  // as the GPU has it
    const double shift = kOcclusionDepthMargin + 2.0 * clipDepthRounding(grownForRounding(groupBox), viewProjection);
    EXPECT_GT(shift, 1.5 * kOcclusionDepthMargin) << "the box's rounding is not negligible against the margin";
    const float faceZ = groupFaceAt(2.0 * shift);
    Rig rig(makeWallAndHiddenGroupScene(faceZ, kLeaves));
    const SceneHierarchy& h = rig.scene.authored;
    ASSERT_EQ(h.bvh.leafCount(), uint32_t{kLeaves} + 1);
    const CameraPose pose = rig.scene.viewpoints[0].pose;
    VisibleSet wall, all;
    all.addRange(0, h.bvh.leafCount());
    for (uint32_t leaf = 0; leaf < h.bvh.leafCount(); ++leaf)
        if (h.leafDrawItems[h.leafDrawBegin[leaf]] == 0) wall.addLeaf(leaf);
    for (const char* spec : {"chc++", "chc++:owners"}) {
        auto occluder = rig.occluder(spec);
        EXPECT_TRUE(rig.occludeOnly(h, pose, *occluder, wall) == wall) << spec;
        for (int frame = 1; frame < 4; ++frame) {
            OcclusionStats stats;
            EXPECT_TRUE(rig.occludeOnly(h, pose, *occluder, all, &stats) == wall) << spec << " frame " << frame;
            EXPECT_EQ(stats.nodesOccluded, 1u) << spec << " frame " << frame << ": the group's box, not its leaves";
        }
    }
    expectFramesOfNone(rig, h, pose);
}

TEST(ChcMultiqueries, GrowWhileTheNodesAreLikelyToStayHidden) {
    // Long-hidden nodes (0.99 each) go together; a node that just became hidden ends the group.
    EXPECT_GT(ChcOccluder::staysHidden(20), 0.98);
    EXPECT_LT(ChcOccluder::staysHidden(0), 0.3);
    const std::vector<double> keep(40, ChcOccluder::staysHidden(20));
    const size_t n = ChcOccluder::multiqueryLength(keep, 0);
    EXPECT_GT(n, 4u);
    EXPECT_LT(n, 40u);  // a failed multiquery of many costs many re-queries
    const std::vector<double> fresh(10, ChcOccluder::staysHidden(0));
    EXPECT_EQ(ChcOccluder::multiqueryLength(fresh, 0), 1u);
    EXPECT_EQ(ChcOccluder::multiqueryLength(keep, 39), 1u);
}

// A resize, a hierarchy switch or a minimised window between frames drops the temporal state; the
// frames stay those of `none` at the same size and hierarchy.
TEST(Occluders, StayExactAcrossResizesHierarchySwitchesAndAZeroAreaView) {
    Rig rig(factoryWithRebuiltHierarchy());
    ASSERT_NE(rig.scene.rebuilt.bvh.leafCount(), rig.scene.authored.bvh.leafCount()) << "the switch must change leaves";
    const auto poses = walk(rig.scene, 9);
    struct Step {
        const SceneHierarchy* h;
        int width, height;
    };
    const std::vector<Step> steps = {{&rig.scene.authored, kWidth, kHeight}, {&rig.scene.authored, kWidth, kHeight},
                                     {&rig.scene.authored, 200, 150},        {&rig.scene.rebuilt, 200, 150},
                                     {&rig.scene.rebuilt, 200, 150},         {&rig.scene.rebuilt, 0, 0},
                                     {&rig.scene.authored, kWidth, kHeight}, {&rig.scene.authored, kWidth, kHeight},
                                     {&rig.scene.rebuilt, kWidth, kHeight}};
    for (const char* spec : {"hiz:cpu", "hiz:gpu", "chc++"}) {
        auto occluder = rig.occluder(spec);
        auto none = rig.occluder("none");
        auto authored = culler("simd-aabb", rig.scene.authored), rebuilt = culler("simd-aabb", rig.scene.rebuilt);
        size_t seededSteps = 0;
        for (size_t f = 0; f < steps.size(); ++f) {
            const Step& s = steps[f];
            Culler& c = s.h == &rig.scene.authored ? *authored : *rebuilt;
            VisibleSet drawn, frustum;
            if (s.width == 0) {
                std::string error;
                Frustum fr;
                ASSERT_FALSE(makeFrustum(poses[f], rig.projection(kWidth, kHeight), s.h->bvh.coordinateBound, fr));
                c.cull(fr, frustum, nullptr);
                ASSERT_TRUE(occluder->occlude({s.h, poses[f], rig.projection(kWidth, kHeight), 0, 0}, frustum, drawn,
                                              nullptr, error))
                    << error;
                EXPECT_EQ(drawn, frustum) << spec << ": a zero-area view removes nothing";
                continue;
            }
            const Image expected = rig.frame(*s.h, poses[f], s.width, s.height, c, *none, drawn, frustum);
            OcclusionStats stats;
            const Image got = rig.frame(*s.h, poses[f], s.width, s.height, c, *occluder, drawn, frustum, &stats);
            ASSERT_TRUE(got.rgba == expected.rgba) << spec << " changes pixels at step " << f;
            // Seeded whenever the stage drew depth (not when hiz, without history, finds no leaf
            // bounded on the image to draw as an occluder: then it draws everything).
            EXPECT_EQ(rig.seeded, stats.occluderLeaves > 0) << spec << " step " << f;
            seededSteps += rig.seeded;
            for (const uint32_t leaf : rig.oracle(*s.h, poses[f], s.width, s.height))
                ASSERT_TRUE(drawn.contains(leaf)) << spec << " step " << f << " culls leaf " << leaf;
        }
        EXPECT_GE(seededSteps, steps.size() - 3) << spec;  // the zero-area step and at most two without history
    }
}

// With the robots, forklifts and conveyor loads moving (a pose every half second of animation, so
// that parts move visibly between frames): every culler told what moved and every occluder behind
// it still give none's frames, keep every leaf the oracle sees, and the motion shows in the frames.
TEST(Occluders, StayExactWithMovingObjects) {
    Rig rig(factory());
    SceneMotion motion(rig.scene, HierarchyKind::Authored);
    const SceneHierarchy& h = motion.hierarchy();
    const auto poses = walk(rig.scene, 12);
    auto poseFrame = [&](size_t f) {
        const auto changed = motion.poseAt(0.5 * static_cast<double>(f));
        rig.renderer.objectsMoved(h, motion.transforms(), motion.movedTransforms(), changed);
        rig.ids.objectsMoved(motion.transforms(), motion.movedTransforms());
        return changed;
    };
    std::vector<uint8_t> moving(h.bvh.leafCount(), 0);
    for (const uint32_t node : motion.changedNodes())
        if (h.bvh.isLeaf(node)) moving[h.bvh.leafBegin[node]] = 1;
    std::vector<Image> reference;
    std::vector<std::vector<uint32_t>> oracle;
    size_t movingSeen = 0, framesChangedByMotion = 0;
    {
        auto none = rig.occluder("none");
        auto all = culler("none", h);
        VisibleSet drawn, frustum;
        for (size_t f = 0; f < poses.size(); ++f) {
            poseFrame(f);
            reference.push_back(rig.frame(h, poses[f], kWidth, kHeight, *all, *none, drawn, frustum));
            oracle.push_back(rig.oracle(h, poses[f], kWidth, kHeight));
            for (const uint32_t leaf : oracle.back()) movingSeen += moving[leaf];
        }
        // The same walk with everything at rest: the motion must change what is seen.
        rig.renderer.objectsMoved(h, rig.scene.transforms, motion.movedTransforms(), {});
        for (size_t f = 0; f < poses.size(); ++f)
            framesChangedByMotion +=
                rig.frame(rig.scene.authored, poses[f], kWidth, kHeight, *all, *none, drawn, frustum).rgba !=
                reference[f].rgba;
    }
    EXPECT_GT(movingSeen, 0u) << "no moving part owns a pixel: the walk proves nothing about motion";
    EXPECT_GT(framesChangedByMotion, poses.size() / 2);
    for (const std::string& occluderSpec : allOccluderSpecs()) {
        for (const char* cullerSpec : {"vfc-aabb:all", "simd-aabb", "vfc-obb:pc,mask,tr", "frontier-aabb", "vfc-aabb:tr"}) {
            auto occluder = rig.occluder(occluderSpec);
            auto c = culler(cullerSpec, h);
            VisibleSet drawn, frustum;
            for (size_t f = 0; f < poses.size(); ++f) {
                c->volumesChanged(h.bvh, poseFrame(f));
                const Image image = rig.frame(h, poses[f], kWidth, kHeight, *c, *occluder, drawn, frustum);
                ASSERT_TRUE(image.rgba == reference[f].rgba)
                    << occluderSpec << " behind " << cullerSpec << " changes pixels of frame " << f;
                EXPECT_EQ(rig.seeded, occluderSpec != "none") << occluderSpec << " frame " << f;
                for (const uint32_t leaf : oracle[f])
                    ASSERT_TRUE(drawn.contains(leaf)) << occluderSpec << " behind " << cullerSpec << " frame " << f
                                                      << " culls leaf " << leaf << (moving[leaf] ? " (moving)" : "")
                                                      << ", which owns pixels";
            }
        }
    }
}

}  // namespace
}  // namespace vfc::test
