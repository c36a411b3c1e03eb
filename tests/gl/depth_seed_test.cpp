// Seeding the frame's depth (gl/depth_seed.h): both ways in (the packed copy and the full-view pass)
// put the occluder's depth, pushed back by the margin, into the frame's depth buffer, only where the
// seed fits; and a frame drawn over a seed of its own leaves' depth is byte-identical to the frame
// a cleared buffer gives, while one drawn over a seed in front of them is not, so a wrong seed
// shows in the occluders' pixel tests.
#include "gl/depth_pass.h"
#include "gl/depth_seed.h"
#include "gl/gl_context.h"
#include "gl/gl_loader.h"
#include "gl/readback.h"
#include "gl/render_target.h"
#include "gl/renderer.h"
#include "test_scene.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vfc::test {
namespace {

constexpr int kWidth = 64, kHeight = 48;
constexpr float kStep = 1.0f / 16777215.0f;  // one step of a 24-bit depth buffer
constexpr float kMargin = 16.0f * kStep;

std::unique_ptr<GlContext> context() {
    std::string error;
    auto c = createHeadlessContext(HeadlessBackend::OsMesa, error);
    EXPECT_TRUE(c) << error;
    return c;
}

// Window depths across a width x height image, the far plane in its last column (nothing drawn there).
std::vector<float> depthImage(int width = kWidth, int height = kHeight) {
    std::vector<float> d(size_t(width) * size_t(height));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            d[size_t(y * width + x)] = x == width - 1 ? 1.0f : 0.2f + 0.79f * float(x + width * y) / float(width * height);
    return d;
}

uint32_t floatDepthTexture(const std::vector<float>& depth) {
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, kWidth, kHeight, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    return t;
}

std::vector<float> readDepth(int x = 0, int y = 0, int width = kWidth, int height = kHeight) {
    std::vector<float> d(size_t(width) * size_t(height));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(x, y, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
    return d;
}

// Every pixel within one step of min(depth + margin, 1).
void expectPushedBack(const std::vector<float>& got, const std::vector<float>& depth, const char* what) {
    ASSERT_EQ(got.size(), depth.size());
    size_t wrong = 0;
    for (size_t i = 0; i < got.size(); ++i) wrong += std::fabs(got[i] - std::min(depth[i] + kMargin, 1.0f)) > 1.5f * kStep;
    EXPECT_EQ(wrong, 0u) << what;
}

// A context, the pass, a frame target and a packed seed of depthImage().
class SeedPass : public ::testing::Test {
protected:
    void SetUp() override {
        ctx = context();
        ASSERT_TRUE(ctx);
        std::string error;
        ASSERT_TRUE(pass.init(error)) << error;
        ASSERT_TRUE(target.create(kWidth, kHeight, error)) << error;
        packed.upload(depth.data(), kWidth, kHeight, kMargin);
    }
    std::unique_ptr<GlContext> ctx;
    DepthSeedPass pass;
    RenderTarget target;
    const std::vector<float> depth = depthImage();
    PackedDepthSeed packed;
};

TEST_F(SeedPass, PackedCopyAndFullViewPassBothWriteTheDepthPushedBack) {
    const uint32_t floatTexture = floatDepthTexture(depth);
    const DepthSeed floatSeed{floatTexture, kWidth, kHeight, DepthSeed::Format::Float, kMargin};

    target.bind();
    glClear(GL_DEPTH_BUFFER_BIT);
    EXPECT_EQ(pass.apply(packed.seed()), SeedApplied::Copied) << "RenderTarget's depth takes a copy";
    expectPushedBack(readDepth(), depth, "packed, copied");
    glClear(GL_DEPTH_BUFFER_BIT);
    EXPECT_EQ(pass.apply(floatSeed), SeedApplied::Drawn);
    expectPushedBack(readDepth(), depth, "float, drawn");
    // The window's (here OSMesa's 16x16) default framebuffer takes no copy: the packed seed is drawn.
    const std::vector<float> small = depthImage(8, 8);
    PackedDepthSeed packedSmall;
    packedSmall.upload(small.data(), 8, 8, kMargin);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, 8, 8);
    glClear(GL_DEPTH_BUFFER_BIT);
    EXPECT_EQ(pass.apply(packedSmall.seed()), SeedApplied::Drawn);
    expectPushedBack(readDepth(0, 0, 8, 8), small, "packed, drawn into the default framebuffer");
    // Nor a view off the origin, as the viewer's scene view beside its side bar: the occluder drew
    // at the origin, and vertices there round onto other sub-pixel steps.
    glViewport(5, 3, 8, 8);
    EXPECT_EQ(pass.apply(packedSmall.seed()), SeedApplied::No);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glDeleteTextures(1, &floatTexture);
}

TEST_F(SeedPass, ASeedOfAnotherSizeChangesNothing) {
    target.bind();
    glViewport(0, 0, kWidth - 1, kHeight);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    EXPECT_EQ(pass.apply(packed.seed()), SeedApplied::No);
    glViewport(0, 0, kWidth, kHeight);
    for (const float d : readDepth()) ASSERT_EQ(d, 1.0f);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// The frame over a seed of its own leaves' depth (drawn by an occluder's DepthPass) is the cleared
// frame, by both ways in; a seed a margin in front of that depth hides the leaves' own fragments.
TEST(DepthSeed, AFrameOverItsOwnLeavesDepthIsTheClearedFrame) {
    auto ctx = context();
    ASSERT_TRUE(ctx);
    std::string error;
    const Scene scene = makeCubeGridScene();
    const SceneHierarchy& h = scene.authored;
    Renderer renderer;
    ASSERT_TRUE(renderer.init(scene, SubmitMode::PerLeaf, error)) << error;
    DepthPass depthPass;
    ASSERT_TRUE(depthPass.init(scene, renderer.gpu(), error)) << error;
    ASSERT_TRUE(depthPass.resize(kWidth, kHeight, error)) << error;
    RenderTarget target;
    ASSERT_TRUE(target.create(kWidth, kHeight, error)) << error;
    const Viewpoint& vp = scene.viewpoints[0];
    const Projection projection = Projection::perspective(vp.fovY, double(kWidth) / kHeight, 0.1, 100.0);
    VisibleSet all;
    all.addRange(0, h.bvh.leafCount());
    auto frame = [&](const DepthSeed* seed, bool expectSeeded) {
        target.bind();
        DrawCounters counters;
        renderer.draw(h, all, vp.pose, projection, counters, seed);
        EXPECT_EQ(counters.depthSeeded, expectSeeded);
        return readPixels(kWidth, kHeight);
    };
    const Image cleared = frame(nullptr, false);

    DrawCounters depthCounters;
    depthPass.draw(h, all, glm::mat4(projection.matrix() * vp.pose.viewMatrix()), depthCounters);
    std::vector<float> depth;
    depthPass.readDepth(depth);
    size_t covered = 0;
    for (const float d : depth) covered += d < 1.0f;
    ASSERT_GT(covered, depth.size() / 4) << "the cubes and the floor cover the view";
    PackedDepthSeed packed;
    packed.upload(depth.data(), kWidth, kHeight, kMargin);
    const DepthSeed floatSeed = depthPass.seed(kMargin);
    EXPECT_TRUE(frame(&floatSeed, true).rgba == cleared.rgba) << "float seed";
    const DepthSeed packedSeed = packed.seed();
    EXPECT_TRUE(frame(&packedSeed, true).rgba == cleared.rgba) << "packed seed";

    // In front: the leaves' fragments fail against it, and the background shows where they were.
    const DepthSeed inFront = depthPass.seed(-kMargin);
    EXPECT_FALSE(frame(&inFront, true).rgba == cleared.rgba) << "a seed in front must hide the leaves";
    // With a clip plane the seed is not used (what the plane cuts away may be what it holds).
    renderer.setClipPlane(glm::vec4(0.0f, 1.0f, 0.0f, 1000.0f));
    EXPECT_TRUE(frame(&inFront, false).rgba == cleared.rgba);
    renderer.setClipPlane(std::nullopt);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace vfc::test
