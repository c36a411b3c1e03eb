// Temporal optimizations over long camera paths: on random hierarchies and >= 10^4 frames mixing
// pure rotation about each axis, pure translation, combined motion, pauses, projection changes
// and accumulated rotations past the TR bound, every culler configuration
// - never hides a leaf that the exact reference sees (the first-order bug),
// - returns its BV kind's basic-test visible set, or the documented relation:
//   plane-coherency, masking, n/p indices: identical; octant test on boxes: a superset (it skips
//   the inner planes); octant test on spheres: identical; TR coherency: a subset of the same
//   configuration without TR (it may prove OUTSIDE what the basic test only calls intersecting),
//   never smaller than the exact set; section 5's variants: near/far pair, intersecting-plane
//   cache and index order identical, the view cone a subset, against the paper options alone.
#include "cull_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

namespace vfc::test {
namespace {

struct Configuration {
    std::string spec;
    std::unique_ptr<Culler> culler;
    int kind;
    bool fromLeaves;  // volumesFromLeaves(spec)
    uint32_t options;
    std::string reference;  // spec whose visible set this one is compared with
    enum class Relation { Equal, Superset, Subset, None } relation;
    CullStats total;
};

std::vector<Configuration> configurations() {
    std::vector<Configuration> out;
    for (const std::string& spec : allCullerConfigs()) {
        Configuration c{spec, mustCreate(spec), volumeKindOf(spec), volumesFromLeaves(spec), 0, "",
                        Configuration::Relation::None, {}};
        const size_t colon = spec.find(':');
        const std::string name(cullerNameOf(spec));
        const CullerInfo* info = findCuller(name);
        if (info->paperFamily) {
            std::string error;
            c.options = colon == std::string::npos ? 0 : *parseVfcOptions(spec.substr(colon + 1), info->options, error);
            const uint32_t paper = c.options & kPaperVfcOptions;
            if ((c.options & kFutureVfcOptions) && !(c.options & kOctant)) {
                // Section 5's variants against the same paper options without them (and without TR,
                // whose caches depend on which plane rejects first): nf, ic and io only change how
                // or in which order all six planes are tested, so the set is the same; the cone and
                // TR may prove OUTSIDE what the planes only call intersecting, so a subset.
                c.reference = formatCullerSpec(name, paper & ~kTrCoherency);
                c.relation = (c.options & (kViewCone | kTrCoherency)) ? Configuration::Relation::Subset
                                                                       : Configuration::Relation::Equal;
            } else if (c.options & kFutureVfcOptions) {
                // With the octant test the cached plane joins the three outer ones, so whatever
                // changes the cached plane (ic, nf's partner, the cone's early exits) changes which
                // planes are tested. Without the cone or TR every test is still one of the six
                // planes: a superset of the basic test. With them only the exact checks apply.
                c.reference = name;
                c.relation = (c.options & (kViewCone | kTrCoherency)) ? Configuration::Relation::None
                                                                       : Configuration::Relation::Superset;
            } else if (c.options & kTrCoherency) {
                c.reference = formatCullerSpec(name, c.options & ~kTrCoherency);
                c.relation = Configuration::Relation::Subset;
            } else if ((c.options & kOctant) && info->volume != VolumeKind::Sphere) {
                c.reference = name;
                c.relation = Configuration::Relation::Superset;
            } else if (c.options) {
                c.reference = name;
                c.relation = Configuration::Relation::Equal;
            }
        }
        out.push_back(std::move(c));
    }
    return out;
}

TEST(CullPaths, TemporalOptimizationsKeepTheirDocumentedRelation) {
    Rng rng(7);
    const CullHierarchy h = randomTree(rng, 300);
    ASSERT_FALSE(h.validate()) << *h.validate();
    const std::vector<PathStep> path = mixedPath(rng, 10000);
    std::vector<Configuration> configs = configurations();
    std::vector<uint8_t> verdicts;
    for (auto& c : configs) {
        c.culler->bind(h);
        c.culler->recordVerdicts(&verdicts);
    }
    std::map<std::string, std::vector<uint32_t>> visible;
    VisibleSet set;
    uint64_t failures = 0;
    for (size_t frame = 0; frame < path.size(); ++frame) {
        Frustum f;
        ASSERT_FALSE(makeFrustum(path[frame].pose, path[frame].projection, h.coordinateBound, f));
        // Exact visibility per leaf and kind, computed on demand.
        std::vector<std::array<int8_t, 3>> exact(h.leafCount(), {-1, -1, -1});
        auto exactlyVisible = [&](uint32_t leaf, int kind) {
            int8_t& e = exact[leaf][kind];
            // An empty leaf (a group without children) has no geometry to hide.
            if (e < 0) e = !h.aabb[h.leafNode[leaf]].empty() && exactFor(kind, f, h, h.leafNode[leaf]) != Classification::Outside;
            return e == 1;
        };
        for (auto& c : configs) {
            CullStats stats;
            c.culler->cull(f, set, &stats);
            c.total += stats;
            visible[c.spec] = set.leaves();
            if (c.kind < 0) continue;
            // INSIDE must be exactly inside, also when a temporal cache said so. (An empty group
            // whose planes are all masked is vacuously inside: it has no geometry.)
            for (uint32_t node = 0; node < h.nodeCount(); ++node) {
                if (verdicts[node] == uint8_t(Classification::Inside) && !h.aabb[node].empty() &&
                    !exactlyInside(c.kind, c.fromLeaves, f, h, node) && failures++ < 10)
                    ADD_FAILURE() << c.spec << " said INSIDE for node " << node << " at frame " << frame;
            }
            const auto& v = visible[c.spec];
            for (uint32_t leaf = 0; leaf < h.leafCount(); ++leaf) {
                if (!std::binary_search(v.begin(), v.end(), leaf) && exactlyVisible(leaf, c.kind) && failures++ < 10)
                    ADD_FAILURE() << c.spec << " hid exactly visible leaf " << leaf << " at frame " << frame;
            }
        }
        for (const auto& c : configs) {
            if (c.relation == Configuration::Relation::None) continue;
            const auto& mine = visible[c.spec];
            const auto& ref = visible[c.reference];
            bool ok = true;
            switch (c.relation) {
                case Configuration::Relation::Equal: ok = mine == ref; break;
                case Configuration::Relation::Superset: ok = std::includes(mine.begin(), mine.end(), ref.begin(), ref.end()); break;
                case Configuration::Relation::Subset: ok = std::includes(ref.begin(), ref.end(), mine.begin(), mine.end()); break;
                case Configuration::Relation::None: break;
            }
            if (!ok && failures++ < 10)
                ADD_FAILURE() << c.spec << " breaks its relation to " << c.reference << " at frame " << frame << " ("
                              << mine.size() << " vs " << ref.size() << " leaves)";
        }
    }
    EXPECT_EQ(failures, 0u);
    // Each optimization must actually engage on this path, or the test proves nothing.
    for (const auto& c : configs) {
        if (c.options & kPlaneCoherency) {
            EXPECT_GT(c.total.coherencyHits, 0u) << c.spec;
        }
        if (c.options & kOctant) {
            EXPECT_GT(c.total.octantUses, 0u) << c.spec;
        }
        if (c.options & kMasking) {
            EXPECT_GT(c.total.maskedPlanes, 0u) << c.spec;
        }
        if (c.options & kTrCoherency) {
            EXPECT_GT(c.total.trEarlyOuts, 0u) << c.spec;
        }
        if (c.options & kIntersectCache) {
            EXPECT_GT(c.total.coherencyHits, 0u) << c.spec << ": the cached straddled plane never rejected";
        }
        if ((c.options & kNearFarPair) && !(c.options & kOctant)) {
            EXPECT_GT(c.total.pairedPlanes, 0u) << c.spec;
        }
        if (c.options & kViewCone) {
            EXPECT_GT(c.total.coneRejects, 0u) << c.spec;
        }
    }
    for (const char* spec : {"vfc-aabb", "vfc-aabb:pc,tr", "vfc-aabb:pc,oct,mask,tr,np", "vfc-sphere:pc,oct"}) {
        const auto& c = *std::find_if(configs.begin(), configs.end(), [&](const auto& x) { return x.spec == spec; });
        std::printf("%-28s tests/frame %7.1f  pc hits %7.1f  octant %7.1f  masked %7.1f  tr outs %7.1f\n", spec,
                    double(c.total.planeTests) / path.size(), double(c.total.coherencyHits) / path.size(),
                    double(c.total.octantUses) / path.size(), double(c.total.maskedPlanes) / path.size(),
                    double(c.total.trEarlyOuts) / path.size());
    }
}

// Culler::cull overwrites the counters: a CullStats kept across frames (as the viewer keeps one)
// holds this frame's numbers, equal to those of a fresh CullStats, for every configuration.
TEST(CullStatsContract, CullOverwritesTheCountersEveryFrame) {
    Rng rng(11);
    const CullHierarchy h = randomTree(rng, 300);
    const std::vector<PathStep> path = mixedPath(rng, 60);
    for (const std::string& spec : allCullerConfigs()) {
        auto kept = mustCreate(spec), fresh = mustCreate(spec);
        kept->bind(h);
        fresh->bind(h);
        CullStats keptStats;
        keptStats.nodesVisited = keptStats.planeTests = keptStats.coherencyHits = 12345;  // stale numbers
        VisibleSet a, b;
        uint64_t visited = 0;
        for (size_t frame = 0; frame < path.size(); ++frame) {
            Frustum f;
            ASSERT_FALSE(makeFrustum(path[frame].pose, path[frame].projection, h.coordinateBound, f));
            CullStats freshStats;
            kept->cull(f, a, &keptStats);
            fresh->cull(f, b, &freshStats);
            for (const CullCounterColumn& c : kCullCounterColumns)
                ASSERT_EQ(keptStats.*c.field, freshStats.*c.field) << spec << " frame " << frame << " " << c.name;
            EXPECT_LE(keptStats.nodesVisited, h.nodeCount()) << spec << " frame " << frame;
            visited += keptStats.nodesVisited;
        }
        if (spec != "none") EXPECT_GT(visited, 0u) << spec << " visited nothing: the test would prove nothing";
    }
}

}  // namespace
}  // namespace vfc::test
