// export-gltf -> import: a built-in scene written by `vfcview export-gltf` and loaded back comes
// back with the same authored hierarchy (node for node), triangles and bounds.
//
// What may differ, and why the checks allow it:
// - AABBs: the exporter writes each leaf's local-to-world matrix as the shortest text that reads
//   back to the same float, and the vertices byte for byte; the importer composes the matrix in
//   double and transforms in float as the generator did. The only rounding is the decimal text
//   read as a double and then rounded to float (double rounding), so AABBs must agree to a few
//   ulps of the largest coordinate: the tolerance is 1e-5 of it (in practice they are
//   bit-identical for all three scenes).
// - Spheres and OBBs are fitted to the points (Ritter, PCA), and the importer feeds them in a
//   different order and multiplicity (one point per index, triangles reordered into chunks) than
//   the generator (one point per vertex). Both fits are order-dependent heuristics, so they are
//   not equal (a radius differs by up to 1.4 %, in `cell`); instead each imported leaf's sphere
//   and OBB must contain the original leaf's geometry and be about as tight as the original's.
// - Draw items: the importer splits large primitives into chunks, so a leaf may draw several
//   items where the original drew one; leaves and their triangles are the same.

#include "gltf_test_support.h"

#include "app/export/export_command.h"
#include "scene/loader/scene_loader.h"

#include <algorithm>
#include <cmath>

namespace vfc {
namespace {

// How much looser than the original an imported leaf's volumes may be. Measured (seed 1): radius
// ratio at most 1.0144, OBB volume ratio at most 1.066. The bounds leave room for other seeds and
// still catch volumes fitted to more than the leaf's own geometry.
constexpr float kLooserRadius = 1.05f;
constexpr float kLooserObbVolume = 1.25f;

float obbVolume(const Obb& o) { return 8.0f * o.half.x * o.half.y * o.half.z; }

// World-space points of leaf `l`'s draw items.
std::vector<glm::vec3> leafPoints(const Scene& s, uint32_t l) {
    std::vector<glm::vec3> points;
    for (uint32_t k = s.authored.leafDrawBegin[l]; k < s.authored.leafDrawBegin[l + 1]; ++k) {
        const auto p = test::worldPoints(s, s.drawItems[s.authored.leafDrawItems[k]]);
        points.insert(points.end(), p.begin(), p.end());
    }
    return points;
}

void expectSameAabb(const Aabb& got, const Aabb& want, float tol, uint32_t node) {
    for (int c = 0; c < 3; ++c) {
        ASSERT_NEAR(got.min[c], want.min[c], tol) << "node " << node << " AABB min[" << c << "]";
        ASSERT_NEAR(got.max[c], want.max[c], tol) << "node " << node << " AABB max[" << c << "]";
    }
}

class GltfRoundTrip : public testing::TestWithParam<const char*> {};

TEST_P(GltfRoundTrip, ExportThenImportGivesTheSameTreeCountsAndBounds) {
    const std::string name = GetParam();
    test::TempDir dir;
    const std::string file = (dir.path() / (name + ".glb")).string();
    const std::string_view args[] = {name, "-o", file, "--seed", "1"};
    ASSERT_EQ(runExportGltf(args), 0);

    Scene original, back;
    std::vector<std::string> warnings;
    SceneLoadOptions options;
    options.seed = 1;
    ASSERT_FALSE(loadScene(name, options, original, warnings).has_value());
    const auto err = loadScene(file, {}, back, warnings);
    ASSERT_FALSE(err.has_value()) << *err;
    for (const auto& w : warnings) ADD_FAILURE() << "unexpected warning: " << w;
    test::expectConsistentScene(back);

    const CullHierarchy& a = original.authored.bvh;
    const CullHierarchy& b = back.authored.bvh;
    ASSERT_EQ(b.nodeCount(), a.nodeCount());
    ASSERT_EQ(b.leafCount(), a.leafCount());
    EXPECT_EQ(b.maxDepth, a.maxDepth);
    EXPECT_EQ(back.triangleCount, original.triangleCount);
    const float tol = 1e-5f * a.coordinateBound;
    float worstRadius = 0.0f, worstVolume = 0.0f;
    for (uint32_t i = 0; i < a.nodeCount(); ++i) {
        // Both are depth-first in the same child order, so node i is node i.
        ASSERT_EQ(b.parent[i], a.parent[i]) << "node " << i;
        ASSERT_EQ(b.isLeaf(i), a.isLeaf(i)) << "node " << i;
        expectSameAabb(b.aabb[i], a.aabb[i], tol, i);
        if (!a.isLeaf(i)) continue;
        const uint32_t l = a.leafBegin[i];
        ASSERT_EQ(b.leafTriangles[l], a.leafTriangles[l]) << "leaf " << l;
        for (const glm::vec3& p : leafPoints(original, l)) {
            ASSERT_TRUE(contains(b.sphere[i], p, tol)) << "leaf " << l << ": sphere misses original geometry";
            ASSERT_TRUE(contains(b.obb[i], p, tol)) << "leaf " << l << ": OBB misses original geometry";
        }
        if (a.sphere[i].radius > 0.0f) worstRadius = std::max(worstRadius, b.sphere[i].radius / a.sphere[i].radius);
        if (obbVolume(a.obb[i]) > 0.0f) worstVolume = std::max(worstVolume, obbVolume(b.obb[i]) / obbVolume(a.obb[i]));
    }
    EXPECT_LE(worstRadius, kLooserRadius) << "imported sphere radius / original, worst leaf";
    EXPECT_LE(worstVolume, kLooserObbVolume) << "imported OBB volume / original, worst leaf";
}

INSTANTIATE_TEST_SUITE_P(BuiltinScenes, GltfRoundTrip, testing::Values("factory", "cell", "shopfloor"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace vfc
