// Cullers on a scene whose objects move (--animate): the factory's robots, forklifts and conveyor
// loads posed every frame, the hierarchy refit, every culler told which nodes changed
// (Culler::volumesChanged). Along a camera path of pure translations, pure rotations and pauses,
// the motions TR coherency and the frontier keep their caches through, every configuration
//   - never hides a leaf the exact reference sees on the refit volumes (the first-order bug),
//   - says INSIDE only for nodes exactly inside,
//   - still uses its temporal caches (a culler that forgot everything would pass the above and
//     prove nothing about keeping what did not move),
// and the path really moves objects across the frustum while the camera's motion is coherent.
#include "cull/baseline_cullers.h"
#include "cull_test_support.h"
#include "scene/builtin_scenes.h"
#include "vfc/scene/hierarchy_refit.h"
#include "vfc/scene/scene_motion.h"

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <algorithm>

namespace vfc::test {
namespace {

struct Animated {
    Scene scene;
    CullHierarchy h;
    HierarchyRefitter refitter;
    std::vector<glm::mat4> transforms, frames;
    explicit Animated(std::string_view name) {
        EXPECT_TRUE(makeBuiltinScene(name, kDefaultSceneSeed, scene));
        h = scene.authored.bvh;
        refitter = HierarchyRefitter(scene, scene.authored, scene.animation.animatedTransforms());
        transforms = scene.transforms;
    }
    std::span<const uint32_t> poseAt(double seconds) {
        scene.animation.pose(seconds, transforms, frames);
        return refitter.refit(transforms, h);
    }
};

// From the scene's viewpoint: walks down the hall, turns, stops (objects go on moving), turns the
// other way, walks on; `frames` steps at 30 per second of animation.
std::vector<PathStep> hallPath(const Viewpoint& v, int frames) {
    std::vector<PathStep> path;
    CameraPose pose = v.pose;
    const Projection proj = Projection::perspective(glm::radians(60.0), 16.0 / 9.0, 0.1, v.farDist);
    while (static_cast<int>(path.size()) < frames) {
        const int segment = static_cast<int>(path.size()) / 50 % 5;
        switch (segment) {
            case 0: case 4: pose.position += pose.forward() * 0.08; break;
            case 1: pose.orientation = pose.orientation * glm::angleAxis(0.006, glm::dvec3(0, 1, 0)); break;
            case 2: break;  // a pause: only the objects move
            default: pose.orientation = pose.orientation * glm::angleAxis(-0.009, glm::dvec3(0, 1, 0)); break;
        }
        path.push_back({pose, proj});
    }
    return path;
}

// "vfc-aabb:pc,tr" -> true: the spec's option list names TR coherency.
bool usesTrCoherency(const std::string& spec) {
    const size_t colon = spec.find(':');
    return colon != std::string::npos && ("," + spec.substr(colon + 1) + ",").find(",tr,") != std::string::npos;
}

struct Checked {
    std::string spec;
    std::unique_ptr<Culler> culler;
    int kind;
    bool fromLeaves;
    CullStats total;
    std::vector<uint8_t> verdicts;
};

TEST(MovingObjects, EveryCullerStaysExactAndKeepsWhatDidNotMove) {
    Animated a("factory");
    std::vector<Checked> configs;
    for (const std::string& spec : allCullerConfigs())
        configs.push_back({spec, mustCreate(spec), volumeKindOf(spec), volumesFromLeaves(spec), {}, {}});
    configs.push_back({"frontier-aabb (always keeps its cut)", makeFrontierAabbCuller(FrontierPolicy::AlwaysKeepCut), 0,
                       false, {}, {}});
    a.poseAt(0.0);
    for (Checked& c : configs) {
        c.culler->bind(a.h);
        c.culler->recordVerdicts(&c.verdicts);
    }
    const std::vector<PathStep> path = hallPath(a.scene.viewpoints.front(), 500);
    VisibleSet set;
    size_t failures = 0, crossings = 0;
    std::vector<int8_t> lastExact(a.h.leafCount(), -1);
    for (size_t frame = 1; frame < path.size(); ++frame) {
        const auto changed = a.poseAt(static_cast<double>(frame) / 30.0);
        Frustum f;
        ASSERT_FALSE(makeFrustum(path[frame].pose, path[frame].projection, a.h.coordinateBound, f));
        std::vector<std::array<int8_t, 3>> exact(a.h.leafCount(), {-1, -1, -1});
        auto exactlyVisible = [&](uint32_t leaf, int kind) {
            int8_t& e = exact[leaf][kind];
            if (e < 0) e = !a.h.aabb[a.h.leafNode[leaf]].empty() && exactFor(kind, f, a.h, a.h.leafNode[leaf]) != Classification::Outside;
            return e == 1;
        };
        // A moved leaf that comes into view or leaves it during a coherent camera motion is what a
        // stale cache would get wrong.
        for (const uint32_t node : changed) {
            if (!a.h.isLeaf(node)) continue;
            const uint32_t leaf = a.h.leafBegin[node];
            const int8_t now = exactlyVisible(leaf, 0) ? 1 : 0;
            crossings += lastExact[leaf] >= 0 && lastExact[leaf] != now;
            lastExact[leaf] = now;
        }
        for (Checked& c : configs) {
            c.culler->volumesChanged(a.h, changed);
            CullStats stats;
            c.culler->cull(f, set, &stats);
            c.total += stats;
            if (c.kind < 0) continue;
            for (uint32_t node = 0; node < a.h.nodeCount(); ++node)
                if (c.verdicts[node] == uint8_t(Classification::Inside) && !a.h.aabb[node].empty() &&
                    !exactlyInside(c.kind, c.fromLeaves, f, a.h, node) && failures++ < 10)
                    ADD_FAILURE() << c.spec << " said INSIDE for node " << node << " at frame " << frame;
            const auto v = set.leaves();
            for (uint32_t leaf = 0; leaf < a.h.leafCount(); ++leaf)
                if (exactlyVisible(leaf, c.kind) && !std::binary_search(v.begin(), v.end(), leaf) && failures++ < 10)
                    ADD_FAILURE() << c.spec << " hid exactly visible leaf " << leaf << " at frame " << frame;
        }
    }
    EXPECT_EQ(failures, 0u);
    EXPECT_GT(crossings, 20u) << "moving parts must enter and leave the view, or this proves nothing";
    for (const Checked& c : configs)
        if (usesTrCoherency(c.spec) || c.spec.starts_with("frontier")) {
            EXPECT_GT(c.total.trEarlyOuts, 0u) << c.spec << " kept nothing of its temporal caches";
        }
}

// Three cubes 20 m in front of a camera that does not move: A starts 50 m to the left (outside),
// B straight ahead, C 50 m to the right (outside, so that the root never becomes INSIDE and A's
// own cached verdict is what decides). A slides into view; every culler, whatever it cached while
// A was outside (TR coherency's OUTSIDE, the frontier's cut, a rejecting plane), must then draw it.
Scene slidingCubeScene() {
    Scene s;
    for (int i = 0; i < 8; ++i)
        s.vertices.push_back(Vertex{glm::vec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1), {0, 0, 1}, {0, 0}});
    s.indices = {0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5, 0, 4, 5, 0, 5, 1, 2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3};
    s.materials.push_back(Material{});
    s.transforms = {glm::translate(glm::mat4(1.0f), {-50, 0, -20}), glm::translate(glm::mat4(1.0f), {0, 0, -20}),
                    glm::translate(glm::mat4(1.0f), {50, 0, -20})};
    s.drawItems = {DrawItem{0, 36, 0, 0, 0}, DrawItem{0, 36, 0, 0, 1}, DrawItem{0, 36, 0, 0, 2}};
    HierarchyBuilder b;
    const int32_t root = b.addGroup(HierarchyBuilder::kNoParent);
    const int32_t group = b.addGroup(root);
    for (uint32_t item = 0; item < 3; ++item) {
        std::vector<glm::vec3> points;
        for (const Vertex& v : s.vertices) points.emplace_back(s.transforms[item] * glm::vec4(v.position, 1.0f));
        b.addLeaf(item == 0 ? group : root, points, 12, item);
    }
    s.authored.bvh = b.build();
    s.authored.leafDrawBegin = {0, 1, 2, 3};
    s.authored.leafDrawItems = {0, 1, 2};
    Joint slide;
    slide.place = s.transforms[0];
    slide.slide = JointMotion{JointMotion::Wave::Sine, 0.0f, 50.0f, 1.0f, 0.0f};  // x = -50 + 50 sin(t)
    slide.transform = 0;
    s.animation.joints.push_back(slide);
    return s;
}

TEST(MovingObjects, ACubeThatSlidesIntoViewIsDrawnByEveryCuller) {
    const Scene scene = slidingCubeScene();
    const Projection proj = Projection::perspective(glm::radians(60.0), 1.0, 0.1, 100.0);
    std::vector<std::pair<std::string, std::unique_ptr<Culler>>> cullers;
    for (const std::string& spec : allCullerConfigs()) cullers.emplace_back(spec, mustCreate(spec));
    cullers.emplace_back("frontier-aabb (always keeps its cut)", makeFrontierAabbCuller(FrontierPolicy::AlwaysKeepCut));
    for (auto& [spec, culler] : cullers) {
        SceneMotion motion(scene, HierarchyKind::Authored);
        const CullHierarchy& h = motion.hierarchy().bvh;
        culler->bind(h);
        VisibleSet set;
        CameraPose pose;
        uint64_t trOuts = 0;
        // A still camera, then a step sideways away from A: its OUTSIDE verdict is cached and
        // trusted (the camera's motion says nothing can have come closer).
        for (const double x : {0.0, 0.0, 0.0, 1.0, 1.0}) {
            pose.position = glm::dvec3(x, 0, 0);
            Frustum f;
            ASSERT_FALSE(makeFrustum(pose, proj, h.coordinateBound, f));
            CullStats st;
            culler->cull(f, set, &st);
            trOuts += st.trEarlyOuts;
            if (spec != "none") {
                ASSERT_EQ(set.leaves(), std::vector<uint32_t>{1}) << spec << ": A and C start outside the view";
            }
        }
        const auto changed = motion.poseAt(M_PI / 2);  // A now at (0, 0, -20), beside B
        culler->volumesChanged(h, changed);
        Frustum f;
        ASSERT_FALSE(makeFrustum(pose, proj, h.coordinateBound, f));
        culler->cull(f, set, nullptr);
        const std::vector<uint32_t> expected = spec == "none" ? std::vector<uint32_t>{0, 1, 2} : std::vector<uint32_t>{0, 1};
        EXPECT_EQ(set.leaves(), expected) << spec << " hid the cube that moved into view";
        // The caches were in use when A moved: TR coherency and the frontier kept A's OUTSIDE.
        // (With the view cone the cone rejects A before any plane test, so TR caches nothing.)
        if ((usesTrCoherency(spec) && spec.find("cone") == std::string::npos) || spec.starts_with("frontier")) {
            EXPECT_GT(trOuts, 0u) << spec << " cached nothing while A was outside: the move proves nothing";
        }
    }
}

}  // namespace
}  // namespace vfc::test
