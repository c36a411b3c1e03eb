// frontier-aabb beyond the sweeps every culler gets (no false negative and INSIDE exact on random
// pairs and on the 10^4-frame mixed path). With the cut always kept (the registry's culler walks
// instead while keeping it costs more, and sweeps sorted lists in long translations), it returns a subset of simd-aabb's visible set (it runs
// simd-aabb's test, and a kept verdict may prove OUTSIDE what a fresh test only calls
// intersecting) and never less than the exact set, on pure translations and rotations where its
// cut is kept, and its kept entries really save tests there. The adaptive one stays exact when it
// switches between its cut and walking.
#include "cull/baseline_cullers.h"
#include "cull_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace vfc::test {
namespace {

std::vector<PathStep> pureMotion(Rng& rng, int frames, bool rotate) {
    std::vector<PathStep> path;
    CameraPose pose;
    pose.position = glm::dvec3(0, 0, 80);
    const Projection proj = Projection::perspective(glm::radians(60.0), 16.0 / 9.0, 0.1, 300);
    const glm::dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    while (static_cast<int>(path.size()) < frames) {
        const glm::dvec3 step = rng.unitVector() * rng.logUniform(1e-3, 0.5);
        const double angle = (rng.below(2) ? 1 : -1) * rng.logUniform(1e-4, 0.02);
        const glm::dvec3 axis = axes[rng.below(3)];
        for (int s = 0; s < 50 && static_cast<int>(path.size()) < frames; ++s) {
            if (rotate) pose.orientation = pose.orientation * glm::angleAxis(angle, axis);
            else pose.position += step;
            if (glm::length(pose.position) > 150) pose.position *= 0.5;
            path.push_back({pose, proj});
        }
    }
    return path;
}

struct Totals {
    uint64_t frames = 0, frontierTests = 0, simdVisits = 0, kept = 0, inside = 0;
};

Totals compareAlong(const CullHierarchy& h, const std::vector<PathStep>& path,
                    FrontierPolicy policy = FrontierPolicy::AlwaysKeepCut) {
    auto frontier = makeFrontierAabbCuller(policy);
    auto simd = mustCreate("simd-aabb");
    frontier->bind(h);
    simd->bind(h);
    Totals t;
    VisibleSet a, b;
    std::vector<uint8_t> va, vb;
    frontier->recordVerdicts(&va);
    simd->recordVerdicts(&vb);
    for (size_t frame = 0; frame < path.size(); ++frame) {
        Frustum f;
        EXPECT_FALSE(makeFrustum(path[frame].pose, path[frame].projection, h.coordinateBound, f));
        CullStats fs, ss;
        frontier->cull(f, a, &fs);
        simd->cull(f, b, &ss);
        // Empty leaves (groups without children) have nothing to draw: every culler draws one
        // tested on its own, and prunes it with an OUTSIDE ancestor; the cut may hold either.
        std::vector<uint32_t> mine = a.leaves(), ref = b.leaves();
        auto empty = [&](uint32_t leaf) { return h.aabb[h.leafNode[leaf]].empty(); };
        std::erase_if(mine, empty);
        std::erase_if(ref, empty);
        if (!std::includes(ref.begin(), ref.end(), mine.begin(), mine.end())) {
            ADD_FAILURE() << "frame " << frame << ": a leaf simd-aabb culls is drawn (" << mine.size() << " vs "
                          << ref.size() << ")";
            for (uint32_t leaf : mine)
                if (!std::binary_search(ref.begin(), ref.end(), leaf))
                    for (int32_t n = int32_t(h.leafNode[leaf]); n >= 0; n = h.parent[n])
                        std::printf("leaf %u node %d: frontier %d simd %d exact %s\n", leaf, n, va[n], vb[n], toString(exactFor(0, f, h, uint32_t(n))));
            return t;
        }
        // INSIDE, kept or tested, must be exactly inside.
        for (uint32_t node = 0; node < h.nodeCount(); ++node) {
            if (va[node] == uint8_t(Classification::Inside) && !h.aabb[node].empty() &&
                exactFor(0, f, h, node) != Classification::Inside) {
                ADD_FAILURE() << "frame " << frame << ": node " << node << " said INSIDE, exactly "
                              << toString(exactFor(0, f, h, node));
                return t;
            }
            t.inside += va[node] == uint8_t(Classification::Inside);
        }
        for (uint32_t leaf = 0; leaf < h.leafCount(); ++leaf) {
            const uint32_t node = h.leafNode[leaf];
            if (!h.aabb[node].empty() && exactFor(0, f, h, node) != Classification::Outside &&
                !std::binary_search(mine.begin(), mine.end(), leaf)) {
                ADD_FAILURE() << "frame " << frame << ": exactly visible leaf " << leaf << " hidden";
                return t;
            }
        }
        ++t.frames;
        t.frontierTests += fs.nodesVisited;
        t.simdVisits += ss.nodesVisited;
        t.kept += fs.trEarlyOuts;
    }
    return t;
}

TEST(FrontierCuller, PureTranslationKeepsTheCutAndStaysExact) {
    Rng rng(31);
    const CullHierarchy h = randomTree(rng, 2000);
    const Totals t = compareAlong(h, pureMotion(rng, 3000, false));
    ASSERT_EQ(t.frames, 3000u);
    EXPECT_GT(t.kept, t.frames * 10) << "entries kept per frame";
    EXPECT_GT(t.inside, t.frames) << "INSIDE verdicts to check";
    EXPECT_LT(t.frontierTests * 2, t.simdVisits) << "the kept cut must save most tests";
    std::printf("translation: %.1f tests/frame (simd-aabb visits %.1f), %.1f entries kept\n",
                double(t.frontierTests) / t.frames, double(t.simdVisits) / t.frames, double(t.kept) / t.frames);
}

TEST(FrontierCuller, PureRotationKeepsTheCutAndStaysExact) {
    Rng rng(37);
    const CullHierarchy h = randomTree(rng, 2000);
    const Totals t = compareAlong(h, pureMotion(rng, 3000, true));
    ASSERT_EQ(t.frames, 3000u);
    EXPECT_GT(t.kept, t.frames * 10);
    EXPECT_LT(t.frontierTests * 2, t.simdVisits);
    std::printf("rotation: %.1f tests/frame (simd-aabb visits %.1f), %.1f entries kept\n",
                double(t.frontierTests) / t.frames, double(t.simdVisits) / t.frames, double(t.kept) / t.frames);
}

// A translation so fast that most of the cut changes at every update (the camera jumps 120 units
// to and fro across a scene 200 across, a pure translation each frame): keeping the cut means
// building it again from the root every other frame and refining most entries in between, which
// tests more nodes than walking (1.8x here). The adaptive culler must walk instead (it once
// alternated rebuilds and updates on the city's translation, 1.28-1.40x simd-aabb's time); with the cut
// always kept it does alternate, which shows the path is one.
TEST(FrontierCuller, AdaptiveWalksWhenMostOfTheCutChangesAtEveryUpdate) {
    Rng rng(43);
    const CullHierarchy h = randomTree(rng, 2000);
    std::vector<PathStep> path;
    CameraPose pose;
    pose.position = glm::dvec3(0, 0, 60);
    const Projection proj = Projection::perspective(glm::radians(60.0), 16.0 / 9.0, 0.1, 300);
    for (int frame = 0; frame < 600; ++frame) {
        pose.position.x = frame % 2 ? 60.0 : -60.0;
        path.push_back({pose, proj});
    }
    const Totals kept = compareAlong(h, path, FrontierPolicy::AlwaysKeepCut);
    const Totals adaptive = compareAlong(h, path, FrontierPolicy::Adaptive);
    ASSERT_EQ(kept.frames, path.size());
    ASSERT_EQ(adaptive.frames, path.size());
    EXPECT_GT(kept.frontierTests, kept.simdVisits + kept.simdVisits / 4)
        << "keeping this cut does not cost more tests than walking: the path proves nothing";
    EXPECT_LE(adaptive.frontierTests, adaptive.simdVisits + adaptive.simdVisits / 50)
        << "the adaptive culler kept trying its cut (" << double(adaptive.frontierTests) / path.size()
        << " tests a frame against simd-aabb's " << double(adaptive.simdVisits) / path.size() << " visits)";
}

// A long pure translation: the registry's culler builds its translation sweep once walking has
// cost what building it costs, and from then on compares a few list entries a frame instead of
// walking; built at once, the same. Both stay within simd-aabb's set and never below the exact one.
TEST(FrontierCuller, LongTranslationsAreSwept) {
    Rng rng(61);
    const CullHierarchy h = randomTree(rng, 2000);
    const std::vector<PathStep> path = pureMotion(rng, 3000, false);
    for (FrontierPolicy policy : {FrontierPolicy::Adaptive, FrontierPolicy::SweepsAtOnce}) {
        const Totals t = compareAlong(h, path, policy);
        ASSERT_EQ(t.frames, path.size());
        EXPECT_LT(t.frontierTests * 4, t.simdVisits)
            << "sweeping: " << double(t.frontierTests) / t.frames << " entries a frame against simd-aabb's "
            << double(t.simdVisits) / t.frames << " visits";
    }
}

TEST(FrontierCuller, MixedMotionStaysASubsetOfSimdAabb) {
    Rng rng(41);
    const CullHierarchy h = randomTree(rng, 600);
    const std::vector<PathStep> path = mixedPath(rng, 5000);
    for (FrontierPolicy policy : {FrontierPolicy::AlwaysKeepCut, FrontierPolicy::Adaptive, FrontierPolicy::SweepsAtOnce}) {
        const Totals t = compareAlong(h, path, policy);
        EXPECT_EQ(t.frames, 5000u);
        EXPECT_GT(t.kept, 0u);
    }
}

// A rebind (another scene) or invalidate() (objects moved) drops the cut: the next frames match
// a new culler's exactly.
TEST(FrontierCuller, RebindAndInvalidateDropTheCut) {
    Rng rng(43);
    const CullHierarchy first = randomTree(rng, 500), second = randomTree(rng, 500);
    const std::vector<PathStep> path = pureMotion(rng, 200, false);
    auto reused = makeFrontierAabbCuller(FrontierPolicy::AlwaysKeepCut);
    reused->bind(first);
    VisibleSet a, b;
    for (const PathStep& s : path) reused->cull(mustMakeFrustum(s.pose, s.projection, first.coordinateBound), a, nullptr);
    for (int round = 0; round < 2; ++round) {
        if (round == 0) reused->bind(second);
        else reused->invalidate();
        auto fresh = makeFrontierAabbCuller(FrontierPolicy::AlwaysKeepCut);
        fresh->bind(second);
        for (const PathStep& s : path) {
            const Frustum f = mustMakeFrustum(s.pose, s.projection, second.coordinateBound);
            reused->cull(f, a, nullptr);
            fresh->cull(f, b, nullptr);
            ASSERT_EQ(a, b) << (round == 0 ? "after bind" : "after invalidate");
        }
    }
}

// A view repeated bit for bit (a camera at rest) is answered from the last frame from its third
// repeat on (repeated_view.h): nothing tested, simd-aabb's set, whatever the caller's set held. A volume that moves
// while the camera rests, or an invalidate(), ends that: the next frame is culled again.
TEST(FrontierCuller, RepeatedViewReusesTheLastSetUntilAVolumeMoves) {
    Rng rng(47);
    CullHierarchy h = randomTree(rng, 800);
    CameraPose pose;
    pose.position = glm::dvec3(0, 0, 80);
    const Projection proj = Projection::perspective(glm::radians(60.0), 16.0 / 9.0, 0.1, 300);
    const Frustum f = mustMakeFrustum(pose, proj, h.coordinateBound);
    auto frontier = mustCreate("frontier-aabb");
    auto simd = mustCreate("simd-aabb");
    frontier->bind(h);
    simd->bind(h);
    VisibleSet reference;
    simd->cull(f, reference, nullptr);
    ASSERT_GT(reference.leafCount(), 10u);
    std::vector<uint64_t> tested;
    std::vector<uint8_t> verdicts, culledVerdicts;
    frontier->recordVerdicts(&verdicts);
    for (int frame = 0; frame < 5; ++frame) {
        VisibleSet out;
        out.addRange(0, h.leafCount());  // stale content the culler must replace
        verdicts.assign(3, 0);           // likewise
        CullStats stats;
        frontier->cull(f, out, &stats);
        ASSERT_EQ(out, reference) << "frame " << frame;
        EXPECT_EQ(stats.visibleLeaves, reference.leafCount());
        tested.push_back(stats.nodesVisited);
        // The bounds view shows the verdicts the reused set was made with.
        if (frame == 2) culledVerdicts = verdicts;
        if (frame > 2) EXPECT_EQ(verdicts, culledVerdicts) << "frame " << frame;
    }
    ASSERT_EQ(culledVerdicts.size(), h.nodeCount());
    frontier->recordVerdicts(nullptr);

    // A camera that drifted by less than the float planes resolve is another view: its exact
    // frustum differs, and so may what a kept verdict proves about it.
    CameraPose drifted = pose;
    drifted.position.x = std::nextafter(pose.position.x, 1e9);
    const Frustum g = mustMakeFrustum(drifted, proj, h.coordinateBound);
    ASSERT_EQ(std::memcmp(g.planes.data(), f.planes.data(), sizeof(f.planes)), 0) << "the drift must not reach the float planes";
    {
        VisibleSet out;
        CullStats stats;
        frontier->cull(g, out, &stats);
        EXPECT_EQ(out, reference);
        EXPECT_GT(stats.nodesVisited, 0u) << "a drifted pose is not a repeated view";
        frontier->cull(f, out, nullptr);  // back to the view at rest
    }
    EXPECT_GT(tested[0], 0u);
    EXPECT_GT(tested[1], 0u) << "the first repeat is culled (the pose only was kept)";
    EXPECT_GT(tested[2], 0u) << "the second repeat is culled (and its set kept)";
    EXPECT_EQ(tested[3], 0u) << "later repeats reuse it";
    EXPECT_EQ(tested[4], 0u);

    // Move a visible leaf behind the eye while the camera rests, and refit its ancestors.
    const uint32_t leaf = reference.ranges().front().begin;
    std::vector<uint32_t> changed{static_cast<uint32_t>(h.leafNode[leaf])};
    h.aabb[changed[0]] = Aabb{glm::vec3(-0.5f, -0.5f, 81.0f), glm::vec3(0.5f, 0.5f, 82.0f)};
    for (int32_t n = h.parent[changed[0]]; n >= 0; n = h.parent[n]) {
        Aabb box;
        for (auto c = static_cast<uint32_t>(n) + 1; c < h.subtreeEnd[n]; ++c)
            if (h.parent[c] == n) box.expand(h.aabb[c]);
        h.aabb[n] = box;
        changed.push_back(static_cast<uint32_t>(n));
    }
    frontier->volumesChanged(h, changed);
    simd->volumesChanged(h, changed);
    simd->cull(f, reference, nullptr);
    ASSERT_FALSE(reference.contains(leaf));
    VisibleSet out;
    CullStats stats;
    frontier->cull(f, out, &stats);
    EXPECT_EQ(out, reference) << "a moved volume ends the reuse";
    EXPECT_GT(stats.nodesVisited, 0u);
    frontier->cull(f, out, nullptr);
    frontier->invalidate();
    CullStats afterInvalidate;
    frontier->cull(f, out, &afterInvalidate);
    EXPECT_EQ(out, reference);
    EXPECT_GT(afterInvalidate.nodesVisited, 0u) << "invalidate() ends the reuse";
}

}  // namespace
}  // namespace vfc::test
