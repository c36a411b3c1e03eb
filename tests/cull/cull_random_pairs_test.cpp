// Zero false negatives for every culler and every combination of options against the exact
// double-precision reference, over more than 10^6 random volume/frustum pairs per culler
// (asymmetric frusta, coordinates near 1e5, volumes straddling the eye, tiny and huge volumes).
// INSIDE verdicts must be truly inside. False-positive rates are printed, not hidden.
#include "cull_test_support.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <map>

namespace vfc::test {
namespace {

struct Tally {
    uint64_t pairs = 0, visibleOutside = 0, exactOutside = 0, insideVerdicts = 0;
    // The same for ordinary trials only (no 1e5 offsets, no huge volumes), where the rounding
    // slack is small: the false-positive rate there is the test's own conservativeness.
    uint64_t ordinaryVisibleOutside = 0, ordinaryExactOutside = 0;
};

// A flat hierarchy: one root whose volume is poisoned by a NaN leaf, so every other leaf is
// classified on its own. Also holds an empty and an infinite leaf, which must stay visible.
CullHierarchy flatHierarchy(Rng& rng, const Frustum& f, int leaves, bool allowHuge) {
    HierarchyBuilder b;
    const int32_t root = b.addGroup(HierarchyBuilder::kNoParent);
    for (int i = 0; i < leaves; ++i) {
        const TestVolumes v = randomVolumesNear(rng, f, allowHuge);
        b.addLeafVolumes(root, v.aabb, v.obb, v.sphere, 1);
    }
    const float inf = INFINITY;
    b.addLeafVolumes(root, Aabb{glm::vec3(NAN), glm::vec3(NAN)}, Obb{glm::vec3(NAN), glm::mat3(1), glm::vec3(NAN)},
                     Sphere{glm::vec3(NAN), NAN}, 1);
    b.addLeafVolumes(root, Aabb{}, Obb{}, Sphere{}, 1);
    b.addLeafVolumes(root, Aabb{glm::vec3(-inf), glm::vec3(inf)}, Obb{glm::vec3(0), glm::mat3(1), glm::vec3(inf)},
                     Sphere{glm::vec3(0), inf}, 1);
    return b.build();
}

uint64_t pairsPerCuller() {
    // 10^6 by default. VFC_PAIRS_PER_CULLER changes it: larger for a soak, smaller in the
    // sanitizer tree, whose job is memory errors (the optimized tree runs the full count).
    const char* s = std::getenv("VFC_PAIRS_PER_CULLER");
    const long long n = s ? std::atoll(s) : 0;
    return n >= 1000 ? static_cast<uint64_t>(n) : 1000000ull;
}

TEST(CullRandomPairs, NoCullerEverHidesAVisibleVolume) {
    const std::vector<std::string> specs = allCullerConfigs();
    std::vector<std::unique_ptr<Culler>> cullers;
    for (const auto& s : specs) cullers.push_back(mustCreate(s));
    std::map<std::string, Tally> tally;
    Rng rng(20261213);
    constexpr int kLeaves = 1000;
    const uint64_t frusta = pairsPerCuller() / kLeaves;
    std::vector<uint8_t> verdicts;
    VisibleSet visible;
    uint64_t failures = 0;
    for (uint64_t t = 0; t < frusta; ++t) {
        // One trial in eight far from the origin, one in eight with huge volumes.
        const bool farAway = t % 8 == 0, huge = t % 8 == 1, ordinary = !farAway && !huge;
        const Frustum guess = randomFrustum(rng, 0.0f, farAway);
        const CullHierarchy h = flatHierarchy(rng, guess, kLeaves, huge);
        Frustum f;
        ASSERT_FALSE(makeFrustum(guess.pose, guess.projection, h.coordinateBound, f));
        // Exact verdicts per leaf node and kind.
        std::vector<std::array<Classification, 3>> exact(h.nodeCount());
        for (uint32_t node = 1; node < h.nodeCount(); ++node)
            for (int k = 0; k < 3; ++k) exact[node][k] = exactFor(k, f, h, node);
        for (size_t c = 0; c < cullers.size(); ++c) {
            Culler& culler = *cullers[c];
            const int kind = volumeKindOf(specs[c]);
            culler.bind(h);
            culler.recordVerdicts(&verdicts);
            CullStats stats;
            culler.cull(f, visible, &stats);
            culler.recordVerdicts(nullptr);
            Tally& ty = tally[specs[c]];
            for (uint32_t leaf = 0; leaf < h.leafCount(); ++leaf) {
                const uint32_t node = h.leafNode[leaf];
                const bool isVisible = visible.contains(leaf);
                const bool special = leaf >= kLeaves;  // NaN, empty, infinite
                if (special) {
                    if (!isVisible && failures++ < 20)
                        ADD_FAILURE() << specs[c] << " culled a NaN/empty/infinite volume (leaf " << leaf << ")";
                    continue;
                }
                if (kind < 0) continue;
                const Classification ex = exact[node][kind];
                ++ty.pairs;
                ty.exactOutside += ex == Classification::Outside;
                ty.visibleOutside += (isVisible && ex == Classification::Outside);
                if (ordinary) {
                    ty.ordinaryExactOutside += ex == Classification::Outside;
                    ty.ordinaryVisibleOutside += (isVisible && ex == Classification::Outside);
                }
                if (!isVisible && ex != Classification::Outside && failures++ < 20)
                    ADD_FAILURE() << specs[c] << " hid a visible volume: frustum " << t << " leaf " << leaf
                                  << " exact=" << toString(ex);
                if (verdicts[node] == uint8_t(Classification::Inside)) {
                    ++ty.insideVerdicts;
                    if (ex != Classification::Inside && failures++ < 20)
                        ADD_FAILURE() << specs[c] << " said INSIDE for a volume that is " << toString(ex)
                                      << ": frustum " << t << " leaf " << leaf;
                }
            }
        }
    }
    EXPECT_EQ(failures, 0u);
    // False positives: volumes exactly outside that the culler still reports visible, as a share
    // of all exactly-outside volumes; "ordinary" leaves out the far-offset and huge-volume trials.
    std::printf("%-30s %9s %8s %10s %10s\n", "culler", "pairs", "inside", "fp % all", "fp % ord.");
    auto pct = [](uint64_t a, uint64_t b) { return b ? 100.0 * double(a) / double(b) : 0.0; };
    for (const auto& [spec, ty] : tally) {
        if (ty.pairs == 0) continue;
        EXPECT_GE(ty.pairs, pairsPerCuller() - 1) << spec;
        std::printf("%-30s %9llu %8llu %9.2f%% %9.2f%%\n", spec.c_str(), (unsigned long long)ty.pairs,
                    (unsigned long long)ty.insideVerdicts, pct(ty.visibleOutside, ty.exactOutside),
                    pct(ty.ordinaryVisibleOutside, ty.ordinaryExactOutside));
    }
    // The exact baseline's corner and edge test removes false positives the plane loop keeps
    // (what remains is the rounding slack).
    EXPECT_LT(tally["exact-sphere"].visibleOutside, tally["plane-sphere"].visibleOutside);
}

}  // namespace
}  // namespace vfc::test
