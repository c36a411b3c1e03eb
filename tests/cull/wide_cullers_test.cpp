// The wide-tree and flat cullers beyond the exactness sweeps every culler gets (random pairs,
// paths): the collapsed tree's structure, and every SIMD level returning exactly what its scalar
// twin returns (visible sets, counters and verdicts), on random, flat and very deep hierarchies.
#include "cull/wide_tree.h"
#include "cull_test_support.h"
#include "vfc/cull/simd_level.h"

#include <gtest/gtest.h>

namespace vfc::test {
namespace {

// A root with many direct children (more than any width: virtual slots), one of them empty.
CullHierarchy wideRoot(Rng& rng, int leaves) {
    HierarchyBuilder b;
    const int32_t root = b.addGroup(HierarchyBuilder::kNoParent);
    for (int i = 0; i < leaves; ++i) {
        const glm::dvec3 c = rng.unitVector() * rng.uniform(0, 200);
        std::vector<glm::vec3> pts;
        for (int k = 0; k < 4; ++k) pts.emplace_back(c + rng.unitVector() * rng.logUniform(0.01, 5));
        b.addLeaf(root, pts, 2);
    }
    b.addGroup(root);  // an empty group: a leaf without geometry
    return b.build();
}

// A chain of nested groups, a leaf hanging off every level: deeper than any recursion could go.
CullHierarchy deepChain(Rng& rng, int depth) {
    HierarchyBuilder b;
    int32_t g = b.addGroup(HierarchyBuilder::kNoParent);
    for (int level = 0; level < depth; ++level) {
        const glm::dvec3 c = glm::dvec3(0, 0, -double(level) * 0.05) + rng.unitVector() * 0.5;
        b.addLeafBox(g, Aabb{glm::vec3(c), glm::vec3(c + glm::dvec3(0.1))}, 1);
        g = b.addGroup(g);
    }
    return b.build();
}

template <int W>
void expectWellFormed(const CullHierarchy& h) {
    WideTree<W> t;
    t.build(h);
    ASSERT_FALSE(t.nodes.empty());
    std::vector<uint32_t> reached(t.nodes.size(), 0);
    // (node, the leaf range it must cover exactly)
    std::vector<std::array<uint32_t, 3>> work{{0, 0, h.leafCount()}};
    reached[0] = 1;
    while (!work.empty()) {
        const auto [index, begin, end] = work.back();
        work.pop_back();
        const WideNode<W>& n = t.nodes[index];
        ASSERT_GE(n.count, 1u);
        ASSERT_LE(n.count, uint32_t(W));
        uint32_t next = begin;
        for (uint32_t j = 0; j < n.count; ++j) {
            ASSERT_EQ(n.leafBegin[j], next) << "slots in leaf order, no gap";
            ASSERT_LT(n.leafBegin[j], n.leafEnd[j]) << "every slot covers a leaf at least";
            next = n.leafEnd[j];
            if (n.node[j] != kVirtualSlot) {
                EXPECT_EQ(n.leafBegin[j], h.leafBegin[n.node[j]]);
                EXPECT_EQ(n.leafEnd[j], h.leafEnd[n.node[j]]);
            }
            const bool internal = (n.internalLanes >> j) & 1u;
            EXPECT_EQ(internal, n.child[j] != kNoWideChild);
            EXPECT_EQ(internal, n.node[j] == kVirtualSlot || !h.isLeaf(n.node[j]));
            // The slot's box holds every leaf box below it (NaN: never culled, holds anything).
            if (!std::isnan(n.bound[0][j])) {
                for (uint32_t leaf = n.leafBegin[j]; leaf < n.leafEnd[j]; ++leaf) {
                    const Aabb& b = h.aabb[h.leafNode[leaf]];
                    if (b.empty()) continue;
                    for (int a = 0; a < 3; ++a) {
                        EXPECT_LE(n.bound[a][j], b.min[a]);
                        EXPECT_GE(n.bound[3 + a][j], b.max[a]);
                    }
                }
            }
            if (internal) {
                ASSERT_LT(n.child[j], t.nodes.size());
                ASSERT_EQ(reached[n.child[j]]++, 0u) << "each wide node has one parent slot";
                work.push_back({n.child[j], n.leafBegin[j], n.leafEnd[j]});
            }
        }
        EXPECT_EQ(next, end) << "the slots cover their parent's leaves exactly";
        for (uint32_t j = n.count; j < W; ++j) EXPECT_TRUE(std::isnan(n.bound[0][j])) << "unused slot";
    }
    for (uint32_t r : reached) EXPECT_EQ(r, 1u) << "every wide node is reachable";
}

TEST(WideTree, CoversEveryLeafOnceInOrderWithContainingBoxes) {
    Rng rng(3);
    for (const CullHierarchy& h : {randomTree(rng, 400), wideRoot(rng, 1000), deepChain(rng, 50)}) {
        ASSERT_FALSE(h.validate()) << *h.validate();
        expectWellFormed<4>(h);
        expectWellFormed<8>(h);
    }
}

TEST(WideTree, CollapsesABinaryTreeIntoFullNodes) {
    // A complete binary tree of depth 9: 511 inner nodes, 512 leaves.
    HierarchyBuilder b;
    std::vector<int32_t> level{b.addGroup(HierarchyBuilder::kNoParent)};
    for (int d = 1; d < 9; ++d) {
        std::vector<int32_t> next;
        for (int32_t g : level) next.push_back(b.addGroup(g)), next.push_back(b.addGroup(g));
        level = next;
    }
    int i = 0;
    for (int32_t g : level)
        for (int k = 0; k < 2; ++k, ++i) b.addLeafBox(g, Aabb{glm::vec3(float(i)), glm::vec3(float(i) + 0.5f)}, 1);
    const CullHierarchy h = b.build();
    WideTree<8> wide8;
    wide8.build(h);
    WideTree<4> wide4;
    wide4.build(h);
    // Three binary levels collapse into one 8-wide node, two into a 4-wide one: 1 + 8 + 64 nodes
    // of 8 slots; 1 + 4 + 16 + 64 nodes of 4 and 256 of the last level's 2 leaves. The binary
    // tree has 511 inner nodes.
    EXPECT_EQ(wide8.nodes.size(), 73u);
    EXPECT_EQ(wide4.nodes.size(), 341u);
    for (const auto& n : wide8.nodes) EXPECT_EQ(n.count, 8u);
}

struct LevelRun {
    std::vector<std::vector<LeafRange>> visible;
    std::vector<CullStats> stats;
    std::vector<std::vector<uint8_t>> verdicts;
};

LevelRun runAt(SimdLevel level, const std::string& spec, const CullHierarchy& h, const std::vector<Frustum>& views) {
    setSimdLevelCap(level);
    auto culler = mustCreate(spec);
    culler->bind(h);  // the level is chosen here
    setSimdLevelCap(std::nullopt);
    LevelRun run;
    std::vector<uint8_t> verdicts;
    VisibleSet set, fast;
    for (const Frustum& f : views) {
        CullStats s;
        culler->recordVerdicts(&verdicts);
        culler->cull(f, set, &s);
        culler->recordVerdicts(nullptr);
        culler->cull(f, fast, nullptr);
        EXPECT_EQ(set, fast) << spec << ": the counting and the fast instantiation disagree";
        s.cullMicros = 0;
        run.visible.push_back(set.ranges());
        run.stats.push_back(s);
        run.verdicts.push_back(verdicts);
    }
    return run;
}

TEST(WideCullers, EverySimdLevelMatchesItsScalarTwin) {
    Rng rng(17);
    std::vector<SimdLevel> levels{SimdLevel::Scalar};
    if (detectedSimdLevel() >= SimdLevel::Sse2) levels.push_back(SimdLevel::Sse2);
    if (detectedSimdLevel() >= SimdLevel::Avx2) levels.push_back(SimdLevel::Avx2);
    else std::printf("note: this CPU has no AVX2: the AVX2 kernels are not compared here\n");
    // Leaf counts of 64 and 128 (the flat batch's word size) among them.
    const CullHierarchy trees[] = {randomTree(rng, 600), wideRoot(rng, 3000), deepChain(rng, 3000), wideRoot(rng, 63),
                                   wideRoot(rng, 127)};
    for (const CullHierarchy& h : trees) {
        std::vector<Frustum> views;
        for (const PathStep& s : mixedPath(rng, 300)) {
            Frustum f;
            ASSERT_FALSE(makeFrustum(s.pose, s.projection, h.coordinateBound, f));
            views.push_back(f);
        }
        for (int i = 0; i < 200; ++i) views.push_back(randomFrustum(rng, h.coordinateBound, false));
        for (const char* spec : {"wide4-aabb", "wide8-aabb", "flat-aabb"}) {
            const LevelRun scalar = runAt(SimdLevel::Scalar, spec, h, views);
            uint64_t culled = 0, inside = 0;
            for (const CullStats& s : scalar.stats) culled += s.outside, inside += s.inside;
            EXPECT_GT(culled, 0u) << spec << " on " << h.leafCount() << " leaves: nothing culled, the comparison would prove little";
            if (std::string(spec) != "flat-aabb") EXPECT_GT(inside, 0u) << spec;
            for (SimdLevel level : levels) {
                if (level == SimdLevel::Scalar) continue;
                const LevelRun simd = runAt(level, spec, h, views);
                for (size_t v = 0; v < views.size(); ++v) {
                    ASSERT_EQ(simd.visible[v], scalar.visible[v]) << spec << " " << simdLevelName(level) << " view " << v;
                    ASSERT_EQ(simd.verdicts[v], scalar.verdicts[v]) << spec << " " << simdLevelName(level) << " view " << v;
                    for (const CullCounterColumn& c : kCullCounterColumns)
                        ASSERT_EQ(simd.stats[v].*c.field, scalar.stats[v].*c.field)
                            << spec << " " << simdLevelName(level) << " view " << v << " " << c.name;
                }
            }
        }
    }
}

TEST(SimdLevel, NamesParseAndTheCapLimitsTheActiveLevel) {
    for (SimdLevel l : {SimdLevel::Scalar, SimdLevel::Sse2, SimdLevel::Avx2}) EXPECT_EQ(parseSimdLevel(simdLevelName(l)), l);
    EXPECT_FALSE(parseSimdLevel("avx512"));
    setSimdLevelCap(SimdLevel::Scalar);
    EXPECT_EQ(activeSimdLevel(), SimdLevel::Scalar);
    setSimdLevelCap(std::nullopt);
    EXPECT_EQ(activeSimdLevel(), detectedSimdLevel());
}

}  // namespace
}  // namespace vfc::test
