// GPU-driven culling (`--submit gpu`, docs/drawing.md): on the built-in scenes, the cube grid and
// its textured twin, from their viewpoints, close-ups where most leaves are outside and a pose
// inside the scene, on both draw paths (the GPU's draw count and the read-back fallback):
// - the frames are byte-identical to per-leaf `none`;
// - the leaves the compute pass keeps (read back) include every leaf whose box the exact reference
//   does not find outside, and it does cull on the close-ups (else this proves nothing);
// - given a CPU culler's visible set of several ranges, it keeps nothing outside it and everything
//   of it the exact reference sees;
// - its counters are the survivors' commands and triangles.
// The scan it compacts with is checked against a CPU prefix sum on lengths up to three levels.
#include "draw/leaf_draw_items.h"
#include "gl/gl_context.h"
#include "gl/gl_loader.h"
#include "gl/gpu_scan.h"
#include "gl/render_target.h"
#include "gl/renderer.h"
#include "render_helpers.h"
#include "scene/builtin_scenes.h"
#include "test_scene.h"
#include "vfc/cull/registry.h"
#include "vfc/math/exact_classify.h"
#include "vfc/scene/hierarchy_builder.h"
#include "vfc/scene/scene_motion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace vfc::test {
namespace {

constexpr int kWidth = 192, kHeight = 108;

class GpuCull : public OsMesaTest {};

Projection projectionFor(double fovY) { return Projection::perspective(fovY, double(kWidth) / kHeight, 0.1, 100.0); }

CameraPose lookAt(const glm::dvec3& eye, const glm::dvec3& target) {
    CameraPose p;
    p.position = eye;
    p.orientation = glm::quatLookAtRH(glm::normalize(target - eye), glm::dvec3(0, 1, 0));
    return p;
}

// The scene's first two viewpoints, two close-ups on single leaves from just outside their boxes,
// and a pose at the centre of the scene's box looking along +x.
std::vector<CameraPose> posesFor(const Scene& scene, const SceneHierarchy& h) {
    std::vector<CameraPose> poses;
    for (size_t v = 0; v < std::min<size_t>(scene.viewpoints.size(), 2); ++v) poses.push_back(scene.viewpoints[v].pose);
    for (uint32_t leaf : {h.bvh.leafCount() / 3, 2 * h.bvh.leafCount() / 3}) {
        const Aabb& b = h.bvh.aabb[h.bvh.leafNode[leaf]];
        const glm::dvec3 c{b.center()};
        const double r = std::max(0.05, double(glm::length(b.extent())));
        poses.push_back(lookAt(c + glm::normalize(glm::dvec3(1.0, 0.6, 0.8)) * (2.5 * r), c));
    }
    const glm::dvec3 centre{h.bvh.aabb[0].center()};
    poses.push_back(lookAt(centre, centre + glm::dvec3(1, 0, 0)));
    return poses;
}

std::vector<uint32_t> leavesOf(const VisibleSet& v) {
    std::vector<uint32_t> out;
    for (const LeafRange& r : v.ranges())
        for (uint32_t l = r.begin; l < r.end; ++l) out.push_back(l);
    return out;
}

struct Drawn {
    Image image;
    DrawCounters counters;
    std::vector<uint32_t> survivors;
};

Drawn draw(Renderer& renderer, RenderTarget& target, const SceneHierarchy& h, const VisibleSet& visible,
           const CameraPose& pose, double fovY) {
    Drawn d;
    target.bind();
    renderer.draw(h, visible, pose, projectionFor(fovY), d.counters);
    glFinish();
    renderer.readGpuCounters(d.counters);
    d.image = readPixels(kWidth, kHeight);
    if (GpuCuller* g = renderer.gpuCuller()) d.survivors = g->survivingLeaves();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    return d;
}

// Every check of the file for one scene and hierarchy, on both draw paths; returns the leaves the
// close-ups culled, so callers can require that culling happened.
uint64_t checkScene(const Scene& scene, const SceneHierarchy& h, const std::string& name) {
    std::string error;
    RenderTarget target;
    EXPECT_TRUE(target.create(kWidth, kHeight, error)) << error;
    Renderer perLeaf, gpu;
    EXPECT_TRUE(perLeaf.init(scene, SubmitMode::PerLeaf, error)) << error;
    EXPECT_TRUE(gpu.init(scene, SubmitMode::Gpu, error)) << error;
    if (!gpu.gpuCuller()) return 0;
    EXPECT_EQ(gpu.submitMode(), SubmitMode::Gpu);
    EXPECT_TRUE(gpu.gpuCuller()->drawsWithGpuCount()) << "llvmpipe has ARB_indirect_parameters: the count path";
    auto cpuCuller = createCuller("vfc-aabb:pc,mask,np", error);
    EXPECT_TRUE(cpuCuller) << error;
    cpuCuller->bind(h.bvh);
    VisibleSet all;
    all.addRange(0, h.bvh.leafCount());

    const double fovY = scene.viewpoints.empty() ? 1.0 : scene.viewpoints[0].fovY;
    const std::vector<CameraPose> poses = posesFor(scene, h);
    uint64_t closeUpCulled = 0;
    size_t multiRangeInputs = 0;
    for (size_t p = 0; p < poses.size(); ++p) {
        const std::string where = name + ", pose " + std::to_string(p);
        Frustum frustum;
        EXPECT_FALSE(makeFrustum(poses[p], projectionFor(fovY), h.bvh.coordinateBound, frustum)) << where;
        std::vector<uint32_t> exact;
        for (uint32_t l = 0; l < h.bvh.leafCount(); ++l)
            if (classifyExact(frustum, h.bvh.aabb[h.bvh.leafNode[l]]) != Classification::Outside) exact.push_back(l);
        VisibleSet cpuVisible;
        cpuCuller->cull(frustum, cpuVisible, nullptr);
        multiRangeInputs += cpuVisible.ranges().size() > 1;
        const Drawn reference = draw(perLeaf, target, h, all, poses[p], fovY);

        for (bool readBack : {false, true}) {
            gpu.gpuCuller()->forceReadback(readBack);
            const std::string path = where + (readBack ? ", read-back path" : ", draw-count path");
            for (const VisibleSet* input : {&all, &cpuVisible}) {
                const std::string what = path + (input == &all ? ", all leaves" : ", vfc-aabb's set");
                const Drawn d = draw(gpu, target, h, *input, poses[p], fovY);
                EXPECT_TRUE(d.image.rgba == reference.image.rgba) << what << ": pixels differ from per-leaf none";
                const std::vector<uint32_t> in = leavesOf(*input);
                EXPECT_TRUE(std::includes(in.begin(), in.end(), d.survivors.begin(), d.survivors.end()))
                    << what << ": a leaf outside the input set survived";
                std::vector<uint32_t> mustKeep;
                std::set_intersection(in.begin(), in.end(), exact.begin(), exact.end(), std::back_inserter(mustKeep));
                std::vector<uint32_t> hidden;
                std::set_difference(mustKeep.begin(), mustKeep.end(), d.survivors.begin(), d.survivors.end(),
                                    std::back_inserter(hidden));
                EXPECT_TRUE(hidden.empty()) << what << ": " << hidden.size() << " leaves hidden that are not "
                                            << "exactly outside, the first " << (hidden.empty() ? 0 : hidden[0]);
                uint64_t commands = 0, triangles = 0;
                for (uint32_t l : d.survivors)
                    forEachLeafDrawItem(scene, h, l, l + 1, [&](uint32_t, const DrawItem& item) {
                        ++commands;
                        triangles += item.indexCount / 3;
                    });
                EXPECT_EQ(d.counters.commands, commands) << what;
                EXPECT_EQ(d.counters.triangles, triangles) << what;
                EXPECT_EQ(d.counters.gpuCulledLeaves, in.size() - d.survivors.size()) << what;
                if (input == &all && !readBack && p >= poses.size() - 3 && p < poses.size() - 1)
                    closeUpCulled += d.counters.gpuCulledLeaves;
            }
        }
    }
    EXPECT_GT(multiRangeInputs, 0u) << name << ": no pose gave the GPU a visible set of several ranges";
    return closeUpCulled;
}

TEST_F(GpuCull, BuiltInScenesMatchPerLeafAndKeepEveryVisibleLeaf) {
    for (const char* name : {"factory", "cell", "shopfloor"}) {
        std::optional<Scene> scene{Scene{}};
        ASSERT_TRUE(makeBuiltinScene(name, kDefaultSceneSeed, *scene)) << name;
        const uint64_t culled = checkScene(*scene, scene->authored, name);
        // The close-ups see a few leaves of thousands.
        EXPECT_GT(culled, scene->authored.bvh.leafCount()) << name << ": the close-ups culled too little";
    }
}

TEST_F(GpuCull, CubeGridsTexturedOrNotMatchPerLeaf) {
    const Scene plain = makeCubeGridScene(12, 9);
    EXPECT_GT(checkScene(plain, plain.authored, "cube grid"), 0u);
    const Scene textured = texturedCubeGrid();
    EXPECT_GT(checkScene(textured, textured.authored, "textured cube grid"), 0u);
    // The texture runs pass's branch for a texture change inside one leaf's items.
    const SceneHierarchy paired = pairedLeaves(textured.authored);
    ASSERT_FALSE(paired.bvh.validate()) << *paired.bvh.validate();
    auto texture = [&](uint32_t item) { return textured.materials[textured.drawItems[item].material].texture; };
    int changesInside = 0;
    for (uint32_t leaf = 0; leaf < paired.bvh.leafCount(); ++leaf)
        for (uint32_t k = paired.leafDrawBegin[leaf] + 1; k < paired.leafDrawBegin[leaf + 1]; ++k)
            changesInside += texture(paired.leafDrawItems[k]) != texture(paired.leafDrawItems[k - 1]);
    ASSERT_GT(changesInside, 0) << "no leaf changes texture inside: the case is not exercised";
    EXPECT_GT(checkScene(textured, paired, "textured cube grid, two items a leaf"), 0u);
}

// The same leaves as `a` under one root, in reverse leaf order: leaf ordinal j of the result is
// leaf count - 1 - j of `a`, drawing its items.
SceneHierarchy reversedLeaves(const SceneHierarchy& a) {
    const CullHierarchy& h = a.bvh;
    HierarchyBuilder b;
    const int32_t root = b.addGroup(HierarchyBuilder::kNoParent);
    for (uint32_t j = h.leafCount(); j-- > 0;) {
        const uint32_t node = h.leafNode[j];
        b.addLeafVolumes(root, h.aabb[node], h.obb[node], h.sphere[node], h.leafTriangles[j], j);
    }
    SceneHierarchy r;
    r.bvh = b.build();
    for (uint32_t leaf = 0; leaf < r.bvh.leafCount(); ++leaf) {
        const uint32_t from = r.bvh.nodePayload[r.bvh.leafNode[leaf]];
        r.leafDrawBegin.push_back(static_cast<uint32_t>(r.leafDrawItems.size()));
        for (uint32_t k = a.leafDrawBegin[from]; k < a.leafDrawBegin[from + 1]; ++k) r.leafDrawItems.push_back(a.leafDrawItems[k]);
    }
    r.leafDrawBegin.push_back(static_cast<uint32_t>(r.leafDrawItems.size()));
    return r;
}

// Two hierarchies whose leaf ordinals name different items: drawing the same ordinals through
// each, alternately, must draw each one's items (a table kept from the other would not).
TEST_F(GpuCull, SwitchingHierarchiesKeepsEachOnesTables) {
    Scene scene = makeCubeGridScene(12, 9);
    scene.rebuilt = reversedLeaves(scene.authored);
    ASSERT_FALSE(scene.rebuilt.bvh.validate()) << *scene.rebuilt.bvh.validate();
    std::string error;
    RenderTarget target;
    ASSERT_TRUE(target.create(kWidth, kHeight, error)) << error;
    Renderer perLeaf, gpu;
    ASSERT_TRUE(perLeaf.init(scene, SubmitMode::PerLeaf, error)) << error;
    ASSERT_TRUE(gpu.init(scene, SubmitMode::Gpu, error)) << error;
    const Viewpoint& vp = scene.viewpoints[0];
    VisibleSet firstLeaves;  // the same ordinals, other items in each hierarchy
    firstLeaves.addRange(0, scene.authored.bvh.leafCount() * 2 / 5);
    const Drawn authored = draw(perLeaf, target, scene.authored, firstLeaves, vp.pose, vp.fovY);
    const Drawn rebuilt = draw(perLeaf, target, scene.rebuilt, firstLeaves, vp.pose, vp.fovY);
    ASSERT_FALSE(authored.image.rgba == rebuilt.image.rgba) << "the hierarchies must draw differently";
    for (const SceneHierarchy* h : {&scene.authored, &scene.rebuilt, &scene.authored, &scene.rebuilt}) {
        const Drawn d = draw(gpu, target, *h, firstLeaves, vp.pose, vp.fovY);
        EXPECT_TRUE(d.image.rgba == (h == &scene.authored ? authored : rebuilt).image.rgba)
            << (h == &scene.authored ? "authored" : "rebuilt");
        EXPECT_FALSE(d.survivors.empty());
    }
}

// Objects moving (--animate): a cube that starts 200 units aside and slides back into the view.
// The compute pass must cull it at first and keep it once it is back (its box uploaded again:
// Renderer::objectsMoved), drawing the per-leaf path's frames both times.
TEST_F(GpuCull, ACubeThatMovesIntoViewIsKeptByTheComputePass) {
    Scene scene = makeCubeGridScene(12, 9);
    const Viewpoint& vp = scene.viewpoints[0];
    // A cube wholly in view at its place.
    Frustum f;
    ASSERT_FALSE(makeFrustum(vp.pose, projectionFor(vp.fovY), scene.authored.bvh.coordinateBound, f));
    uint32_t leaf = 0;
    while (leaf < scene.authored.bvh.leafCount() &&
           classifyExact(f, scene.authored.bvh.aabb[scene.authored.bvh.leafNode[leaf]]) != Classification::Inside)
        ++leaf;
    ASSERT_LT(leaf, scene.authored.bvh.leafCount());
    const uint32_t item = scene.authored.leafDrawItems[scene.authored.leafDrawBegin[leaf]];
    Joint slide;
    slide.transform = static_cast<int32_t>(scene.drawItems[item].transform);
    slide.place = scene.transforms[scene.drawItems[item].transform];
    slide.slide = JointMotion{JointMotion::Wave::Sine, -200.0f, 200.0f, 1.0f, 0.0f};  // x - 200 + 200 sin(t)
    scene.animation.joints.push_back(slide);
    std::string error;
    RenderTarget target;
    ASSERT_TRUE(target.create(kWidth, kHeight, error)) << error;
    Renderer perLeaf, gpu;
    ASSERT_TRUE(perLeaf.init(scene, SubmitMode::PerLeaf, error)) << error;
    ASSERT_TRUE(gpu.init(scene, SubmitMode::Gpu, error)) << error;
    SceneMotion motion(scene, HierarchyKind::Authored);
    const SceneHierarchy& h = motion.hierarchy();
    VisibleSet all;
    all.addRange(0, h.bvh.leafCount());
    for (const double t : {0.0, M_PI / 2}) {
        const auto changed = motion.poseAt(t);
        for (Renderer* r : {&perLeaf, &gpu}) r->objectsMoved(h, motion.transforms(), motion.movedTransforms(), changed);
        const Drawn reference = draw(perLeaf, target, h, all, vp.pose, vp.fovY);
        const Drawn culled = draw(gpu, target, h, all, vp.pose, vp.fovY);
        EXPECT_TRUE(culled.image.rgba == reference.image.rgba) << "t = " << t;
        const bool kept = std::binary_search(culled.survivors.begin(), culled.survivors.end(), leaf);
        EXPECT_EQ(kept, t > 0.0) << "t = " << t << ": the moving cube " << (kept ? "kept" : "culled");
    }
}

TEST_F(GpuCull, TheScanIsAnExclusivePrefixSumAtEveryLength) {
    std::string error;
    GpuScan scan;
    ASSERT_TRUE(scan.init(error)) << error;
    std::mt19937 rng(11);
    // One block, a block and one, two levels, and past 1024 blocks: three levels.
    for (uint32_t n : {1u, 1023u, 1024u, 1025u, 70001u, 1048576u + 3000u}) {
        std::vector<uint32_t> data(n);
        for (uint32_t& x : data) x = static_cast<uint32_t>(rng() % 8);
        GLuint buffer = 0;
        glGenBuffers(1, &buffer);
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffer);
        glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr{n} * 4, data.data(), GL_DYNAMIC_COPY);
        scan.reserve(n);
        scan.run(buffer, n);
        std::vector<uint32_t> out(n);
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffer);
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr{n} * 4, out.data());
        glDeleteBuffers(1, &buffer);
        uint32_t sum = 0;
        size_t wrong = 0;
        for (uint32_t i = 0; i < n; ++i) {
            wrong += out[i] != sum;
            sum += data[i];
        }
        EXPECT_EQ(wrong, 0u) << n << " elements";
    }
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
}  // namespace vfc::test
