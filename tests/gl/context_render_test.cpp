// The headless contexts render, and render the same pixels; culling never changes a pixel, nor does
// the scene shader's variant for untextured scenes.
#include "gl/gl_context.h"
#include "render_helpers.h"
#include "scene/builtin_scenes.h"
#include "test_scene.h"

#include <gtest/gtest.h>

#include <set>

namespace vfc::test {
namespace {

constexpr int kWidth = 320, kHeight = 180;

size_t distinctColours(const Image& img) {
    std::set<uint32_t> colours;
    for (size_t i = 0; i + 3 < img.rgba.size(); i += 4)
        colours.insert(uint32_t{img.rgba[i]} | uint32_t{img.rgba[i + 1]} << 8 | uint32_t{img.rgba[i + 2]} << 16);
    return colours.size();
}

TEST(HeadlessContext, OsMesaRendersTheScene) {
    std::string error;
    auto ctx = createHeadlessContext(HeadlessBackend::OsMesa, error);
    ASSERT_TRUE(ctx) << error;
    EXPECT_EQ(ctx->backendName(), "osmesa");
    const Scene scene = makeCubeGridScene();
    const Viewpoint& vp = scene.viewpoints[0];
    const RenderedFrame f = renderFrame(scene, vp.pose, vp.fovY, kWidth, kHeight, "none");
    ASSERT_EQ(f.image.rgba.size(), size_t{kWidth} * kHeight * 4);
    EXPECT_EQ(f.triangles, scene.triangleCount);
    // Background, floor checker and two dozen lit cubes: many colours, not a cleared screen.
    EXPECT_GT(distinctColours(f.image), 50u);
}

TEST(HeadlessContext, EglSurfacelessMatchesOsMesaByteForByte) {
    const Scene scene = makeCubeGridScene();
    const Viewpoint& vp = scene.viewpoints[0];
    std::string error;
    RenderedFrame osmesa;
    {
        auto ctx = createHeadlessContext(HeadlessBackend::OsMesa, error);
        ASSERT_TRUE(ctx) << error;
        osmesa = renderFrame(scene, vp.pose, vp.fovY, kWidth, kHeight, "none");
    }
    auto ctx = createHeadlessContext(HeadlessBackend::Egl, error);
    if (!ctx) GTEST_SKIP() << "EGL cannot start here: " << error;
    RecordProperty("egl_backend", std::string(ctx->backendName()));
    const RenderedFrame egl = renderFrame(scene, vp.pose, vp.fovY, kWidth, kHeight, "none");
    EXPECT_TRUE(egl.image.rgba == osmesa.image.rgba) << "EGL (" << ctx->backendName() << ") and OSMesa differ";
}

TEST(HeadlessContext, AutoStartsSomeBackend) {
    std::string error;
    auto ctx = createHeadlessContext(HeadlessBackend::Auto, error);
    ASSERT_TRUE(ctx) << error;
    EXPECT_FALSE(ctx->backendName().empty());
}

// A scene without a textured material is drawn by a fragment shader without the texture lookup
// (kNoTexturesFragmentVariant, docs/drawing.md). Its pixels are those of the full shader, which the
// same scene gets once a material, used by no draw item, has a texture.
TEST(SceneShader, AnUntexturedSceneDrawsTheFullShadersPixels) {
    std::string error;
    auto ctx = createHeadlessContext(HeadlessBackend::OsMesa, error);
    ASSERT_TRUE(ctx) << error;
    Scene untextured;
    ASSERT_TRUE(makeBuiltinScene("factory", kDefaultSceneSeed, untextured));
    Scene withATexture = untextured;
    withATexture.textures.push_back(Texture{"unused", 1, 1, {255, 0, 0, 255}});
    withATexture.materials.push_back(Material{"unused", glm::vec4(1.0f), 0});
    for (const SubmitMode submit : {SubmitMode::PerLeaf, SubmitMode::Indirect})
        for (size_t v = 0; v < std::min<size_t>(untextured.viewpoints.size(), 2); ++v) {
            const Viewpoint& vp = untextured.viewpoints[v];
            const RenderedFrame a = renderFrame(untextured, vp.pose, vp.fovY, kWidth, kHeight, "none", submit);
            const RenderedFrame b = renderFrame(withATexture, vp.pose, vp.fovY, kWidth, kHeight, "none", submit);
            EXPECT_GT(distinctColours(a.image), 50u);
            EXPECT_TRUE(a.image.rgba == b.image.rgba) << "viewpoint " << vp.name << ", submit " << submitModeName(submit);
        }
}

TEST(Culling, NeverChangesAPixel) {
    std::string error;
    auto ctx = createHeadlessContext(HeadlessBackend::OsMesa, error);
    ASSERT_TRUE(ctx) << error;
    const Scene scene = makeCubeGridScene();
    // Poses from a wide view to close-ups where most cubes are outside the frustum.
    std::vector<CameraPose> poses;
    for (int i = 0; i < 4; ++i) {
        CameraPose p;
        p.position = {-4.0 + 2.5 * i, 1.0 + 0.5 * i, 3.0 - 1.5 * i};
        p.orientation = glm::angleAxis(0.6 * i - 0.9, glm::dvec3(0, 1, 0)) * glm::angleAxis(-0.3, glm::dvec3(1, 0, 0));
        poses.push_back(p);
    }
    poses.push_back(scene.viewpoints[0].pose);
    uint64_t culledSomewhere = 0;
    for (size_t i = 0; i < poses.size(); ++i) {
        const RenderedFrame reference = renderFrame(scene, poses[i], 0.9, kWidth, kHeight, "none");
        for (const char* spec : {"vfc-aabb:all", "clip-aabb", "vfc-obb:all", "vfc-sphere:pc,oct,mask"}) {
            const RenderedFrame f = renderFrame(scene, poses[i], 0.9, kWidth, kHeight, spec);
            EXPECT_TRUE(f.image.rgba == reference.image.rgba) << spec << " changed pixels at pose " << i;
            culledSomewhere += reference.triangles - f.triangles;
        }
    }
    EXPECT_GT(culledSomewhere, 0u) << "no pose culled anything: the comparison proves nothing";
}

}  // namespace
}  // namespace vfc::test
