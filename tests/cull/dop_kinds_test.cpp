// The k-DOP kinds (cull/dop_kinds.h): the per-frame decomposition of a normal, the volumes built
// around the leaves' OBBs, the bound never looser than the box's, NaN reaching the root. The
// culler itself is checked with every other configuration in cull_random_pairs_test.cpp and
// cull_paths_test.cpp.
#include "cull/dop_kinds.h"
#include "cull_test_support.h"

#include <gtest/gtest.h>

namespace vfc::test {
namespace {

template <class Axes>
glm::dvec3 axisOf(int k) {
    return glm::dvec3(Axes::kAxes[k][0], Axes::kAxes[k][1], Axes::kAxes[k][2]);
}

// n = sum coef * axis, each term pointing to n's side of every coordinate (a corner of the cone).
template <class Axes>
void expectDecompositionsRebuildTheNormal() {
    Rng rng(11);
    for (int t = 0; t < 20000; ++t) {
        glm::vec3 n = glm::vec3(rng.unitVector());
        if (t < 6) n = glm::vec3(0), n[t % 3] = t < 3 ? 1.0f : -1.0f;  // the axes themselves
        uint8_t axis[3];
        float coef[3];
        Axes::decompose(n, axis, coef);
        glm::dvec3 sum(0.0);
        for (int k = 0; k < 3; ++k) {
            ASSERT_LT(axis[k], Axes::kCount);
            const glm::dvec3 term = double(coef[k]) * axisOf<Axes>(axis[k]);
            for (int c = 0; c < 3; ++c) ASSERT_GE(term[c] * n[c], -1e-7) << "term against n's sign, t=" << t;
            sum += term;
        }
        ASSERT_LT(glm::length(sum - glm::dvec3(n)), 1e-6) << "t=" << t;
    }
}

TEST(DopKinds, DecompositionsRebuildTheNormalFromItsCone) {
    expectDecompositionsRebuildTheNormal<Dop14Axes>();
    expectDecompositionsRebuildTheNormal<Dop18Axes>();
}

CullHierarchy twoLeaves(const Obb& a, const Obb& b) {
    HierarchyBuilder hb;
    const int32_t root = hb.addGroup(HierarchyBuilder::kNoParent);
    for (const Obb& o : {a, b}) hb.addLeafVolumes(root, aabbAround(o), o, sphereAround(o), 12);
    return hb.build();
}

template <class Kind>
void expectLeavesEncloseTheirObbs() {
    Rng rng(12);
    for (int t = 0; t < 500; ++t) {
        auto randomObb = [&] {
            const glm::vec3 c = glm::vec3(rng.unitVector() * rng.logUniform(1e-3, 1e5));
            const glm::vec3 half(float(rng.logUniform(1e-3, 100)), float(rng.logUniform(1e-3, 100)),
                                 float(rng.logUniform(1e-3, 100)));
            return Obb{c, glm::mat3(glm::mat3_cast(rng.rotation())), half};
        };
        const Obb a = randomObb(), b = randomObb();
        const CullHierarchy h = twoLeaves(a, b);
        typename Kind::Data d;
        d.build(h);
        for (uint32_t node = 0; node < h.nodeCount(); ++node) {
            const auto& v = d.dop[node];
            // Every corner of every leaf box below the node (the leaf's own, for a leaf) lies in
            // every slab.
            for (uint32_t l = h.leafBegin[node]; l < h.leafEnd[node]; ++l) {
                const Obb& o = h.obb[h.leafNode[l]];
                for (int corner = 0; corner < 8; ++corner) {
                    const glm::dvec3 p = glm::dvec3(o.center) +
                                         glm::dvec3(o.axes[0]) * double((corner & 1) ? o.half.x : -o.half.x) +
                                         glm::dvec3(o.axes[1]) * double((corner & 2) ? o.half.y : -o.half.y) +
                                         glm::dvec3(o.axes[2]) * double((corner & 4) ? o.half.z : -o.half.z);
                    for (int k = 0; k < Kind::kSlabs; ++k) {
                        const double x = glm::dot(axisOf<typename Kind::SlabAxes>(k), p);
                        ASSERT_LE(double(v[k]), x) << "slab " << k << " node " << node;
                        ASSERT_GE(double(v[Kind::kSlabs + k]), x) << "slab " << k << " node " << node;
                    }
                }
            }
        }
    }
}

TEST(DopKinds, LeafVolumesEncloseTheirObbsAndParentsTheirChildren) {
    expectLeavesEncloseTheirObbs<Dop14Kind>();
    expectLeavesEncloseTheirObbs<Dop18Kind>();
}

// The bound is the tighter of the box's and the DOP's: never looser than the box, and tighter
// for a box turned 45 degrees about z (its face diagonals cut the corners of its AABB).
template <class Kind>
void expectNeverLooserThanTheBoxAndTighterWhenTurned() {
    const Obb turned{glm::vec3(0), glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(45.0f), glm::vec3(0, 0, 1))),
                     glm::vec3(10, 1, 1)};
    const CullHierarchy h = twoLeaves(turned, Obb{glm::vec3(50, 0, 0), glm::mat3(1.0f), glm::vec3(1)});
    typename Kind::Data dop;
    dop.build(h);
    AabbKind::Data box;
    box.build(h);
    Rng rng(13);
    bool tighter = false;
    for (int t = 0; t < 2000; ++t) {
        const Frustum f = randomFrustum(rng, h.coordinateBound, false);
        dop.prepareFrame(f);
        VfcFrame fr;
        prepareVfcFrame(f, kPerformerPlaneOrder, false, fr);
        for (const PlaneRecord& pl : fr.ordered[kNoPlane]) {
            const uint32_t leaf = h.leafNode[0];
            float lo, hi, boxLo, boxHi;
            Kind::template extent<false>(dop, leaf, pl, lo, hi);
            AabbKind::extent<false>(box, leaf, pl, boxLo, boxHi);
            // The DOP's box is the OBB's own box rounded outwards, h.aabb the same box in float:
            // equal up to the rounding of a few ulps.
            const float ulps = 1e-5f * (1.0f + std::fabs(boxLo) + std::fabs(boxHi));
            ASSERT_GE(lo, boxLo - ulps);
            ASSERT_LE(hi, boxHi + ulps);
            if (hi < boxHi - 0.5f || lo > boxLo + 0.5f) tighter = true;
        }
    }
    EXPECT_TRUE(tighter) << Kind::kName << " never tighter than the box for a box turned 45 degrees";
}

TEST(DopKinds, NeverLooserThanTheBoxAndTighterForATurnedBox) {
    expectNeverLooserThanTheBoxAndTighterWhenTurned<Dop14Kind>();
    expectNeverLooserThanTheBoxAndTighterWhenTurned<Dop18Kind>();
}

// A non-finite leaf makes every ancestor NaN (never culled); an empty one is itself NaN (never
// culled) but left out of its ancestors' unions, as HierarchyBuilder leaves it out of their boxes;
// a group with nothing but an empty leaf below it is NaN.
TEST(DopKinds, NonFiniteLeavesReachTheRootAndEmptyOnesAreLeftOut) {
    const Obb unit{glm::vec3(0), glm::mat3(1.0f), glm::vec3(1)};
    for (const bool nonFinite : {false, true}) {
        HierarchyBuilder hb;
        const int32_t root = hb.addGroup(HierarchyBuilder::kNoParent);
        const int32_t group = hb.addGroup(root);
        hb.addLeafVolumes(root, aabbAround(unit), unit, sphereAround(unit), 12);
        if (nonFinite)
            hb.addLeafVolumes(group, Aabb{glm::vec3(NAN), glm::vec3(NAN)}, Obb{glm::vec3(NAN), glm::mat3(1), glm::vec3(1)},
                              Sphere{glm::vec3(NAN), 1}, 12);
        else
            hb.addLeafVolumes(group, Aabb{}, Obb{}, Sphere{}, 12);
        const CullHierarchy h = hb.build();
        Dop18Kind::Data d;
        d.build(h);
        for (uint32_t node = 0; node < h.nodeCount(); ++node) {
            const bool unitLeaf = h.isLeaf(node) && h.obb[node].center == unit.center && !h.obb[node].empty();
            const bool isRoot = node == 0;
            // NaN: the odd leaf itself and its group always; the root only for a non-finite leaf.
            const bool expectNaN = !unitLeaf && (!isRoot || nonFinite);
            EXPECT_EQ(std::isnan(d.dop[node][0]), expectNaN) << "node " << node << (nonFinite ? " non-finite" : " empty");
            EXPECT_EQ(std::isnan(d.sphere[node].w), expectNaN) << "node " << node;
        }
        if (!nonFinite) {  // the root encloses the unit box, and no more
            EXPECT_NEAR(d.dop[0][0], -1.0f, 1e-5f);
            EXPECT_NEAR(d.dop[0][Dop18Kind::kSlabs], 1.0f, 1e-5f);
        }
    }
}

// The bound holds the box: lo <= min n.x and hi >= max n.x over the leaf's OBB corners (in double),
// up to float rounding, for random boxes and planes. Swapped slab ends would fail it at once.
template <class Kind>
void expectBoundsHoldTheBox() {
    Rng rng(14);
    for (int t = 0; t < 300; ++t) {
        const Obb o{glm::vec3(rng.unitVector() * rng.logUniform(1e-2, 1e3)), glm::mat3(glm::mat3_cast(rng.rotation())),
                    glm::vec3(float(rng.logUniform(1e-2, 50)), float(rng.logUniform(1e-2, 50)), float(rng.logUniform(1e-2, 50)))};
        const CullHierarchy h = twoLeaves(o, Obb{glm::vec3(5000), glm::mat3(1.0f), glm::vec3(1)});
        typename Kind::Data d;
        d.build(h);
        const Frustum f = randomFrustum(rng, h.coordinateBound, false);
        d.prepareFrame(f);
        VfcFrame fr;
        prepareVfcFrame(f, kPerformerPlaneOrder, false, fr);
        const uint32_t leaf = h.leafNode[0];
        const Obb& b = h.obb[leaf];
        for (const PlaneRecord& pl : fr.ordered[kNoPlane]) {
            double lo = INFINITY, hi = -INFINITY;
            for (int corner = 0; corner < 8; ++corner) {
                const glm::dvec3 p = glm::dvec3(b.center) + glm::dvec3(b.axes[0]) * double((corner & 1) ? b.half.x : -b.half.x) +
                                     glm::dvec3(b.axes[1]) * double((corner & 2) ? b.half.y : -b.half.y) +
                                     glm::dvec3(b.axes[2]) * double((corner & 4) ? b.half.z : -b.half.z);
                const double x = glm::dot(glm::dvec3(pl.n), p);
                lo = std::min(lo, x), hi = std::max(hi, x);
            }
            float dopLo, dopHi;
            Kind::template extent<false>(d, leaf, pl, dopLo, dopHi);
            const double rounding = 1e-5 * (1.0 + std::fabs(lo) + std::fabs(hi));
            ASSERT_LE(dopLo, lo + rounding) << Kind::kName << " t=" << t << " plane " << int(pl.id);
            ASSERT_GE(dopHi, hi - rounding) << Kind::kName << " t=" << t << " plane " << int(pl.id);
        }
    }
}

TEST(DopKinds, BoundsHoldTheBoxTheyEnclose) {
    expectBoundsHoldTheBox<Dop14Kind>();
    expectBoundsHoldTheBox<Dop18Kind>();
}

}  // namespace
}  // namespace vfc::test
