#include "draw/submit_support.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "draw/draw_records.h"

namespace vfc {
namespace {

IndirectSupport gl45() {
    return IndirectSupport{4, 5, 16, int64_t{128} << 20};
}

Scene sceneOf(size_t transforms, size_t materials, size_t drawItems) {
    Scene s;
    s.transforms.resize(transforms, glm::mat4(1.0f));
    s.materials.resize(materials);
    s.drawItems.resize(drawItems);
    return s;
}

TEST(SubmitSupport, ModesParseAndName) {
    for (SubmitMode m : {SubmitMode::Auto, SubmitMode::Indirect, SubmitMode::PerLeaf})
        EXPECT_EQ(parseSubmitMode(submitModeName(m)), m);
    EXPECT_FALSE(parseSubmitMode("batched"));
    EXPECT_FALSE(parseSubmitMode(""));
}

TEST(SubmitSupport, AutoTakesIndirectWhereTheContextAllowsIt) {
    const Scene s = sceneOf(10, 2, 10);
    std::string error;
    EXPECT_EQ(resolveSubmitMode(SubmitMode::Auto, gl45(), s, error), SubmitMode::Indirect);
    EXPECT_EQ(resolveSubmitMode(SubmitMode::Indirect, gl45(), s, error), SubmitMode::Indirect);
    EXPECT_EQ(resolveSubmitMode(SubmitMode::PerLeaf, gl45(), s, error), SubmitMode::PerLeaf);
    EXPECT_TRUE(error.empty());
}

TEST(SubmitSupport, AutoStaysPerLeafOnSoftwareGl) {
    IndirectSupport llvmpipe = gl45();
    llvmpipe.softwareRenderer = true;
    const Scene s = sceneOf(10, 2, 10);
    std::string error;
    EXPECT_EQ(resolveSubmitMode(SubmitMode::Auto, llvmpipe, s, error), SubmitMode::PerLeaf);
    EXPECT_EQ(resolveSubmitMode(SubmitMode::Indirect, llvmpipe, s, error), SubmitMode::Indirect) << "asked for: given";
}

TEST(SubmitSupport, AGl33ContextFallsBackOrRefusesByName) {
    const Scene s = sceneOf(10, 2, 10);
    const IndirectSupport gl33{3, 3, 0, 0};
    std::string error;
    EXPECT_EQ(resolveSubmitMode(SubmitMode::Auto, gl33, s, error), SubmitMode::PerLeaf);
    EXPECT_TRUE(error.empty());
    EXPECT_FALSE(resolveSubmitMode(SubmitMode::Indirect, gl33, s, error));
    EXPECT_EQ(error, "--submit indirect: needs GL 4.3 (multi-draw indirect, storage buffers); the context is GL 3.3");
    const IndirectSupport gl42{4, 2, 0, 0};
    EXPECT_NE(indirectRefusal(gl42, s), "");
}

TEST(SubmitSupport, AContextWithoutVertexStorageBuffersIsRefused) {
    IndirectSupport noBlocks = gl45();
    noBlocks.vertexStorageBlocks = 2;
    EXPECT_EQ(indirectRefusal(noBlocks, sceneOf(1, 1, 1)),
              "needs 3 storage buffers in the vertex shader; the context allows 2");
}

TEST(SubmitSupport, AScenePastTheStorageBufferLimitIsRefusedNamingTheBuffer) {
    IndirectSupport small = gl45();
    small.maxStorageBlockBytes = 1000;
    EXPECT_EQ(indirectRefusal(small, sceneOf(8, 1, 1)), "");  // 8 x 112 = 896 bytes
    EXPECT_EQ(indirectRefusal(small, sceneOf(9, 1, 1)),
              "the scene's 9 transforms need 1008 bytes of storage buffer; the context allows 1000");
    EXPECT_NE(indirectRefusal(small, sceneOf(1, 40, 1)).find("40 materials"), std::string::npos);
    EXPECT_NE(indirectRefusal(small, sceneOf(1, 1, 200)).find("200 draw items"), std::string::npos);
    std::string error;
    EXPECT_EQ(resolveSubmitMode(SubmitMode::Auto, small, sceneOf(9, 1, 1), error), SubmitMode::PerLeaf);
}

TEST(DrawRecords, HoldThePerLeafUniformValues) {
    Scene s;
    s.transforms = {glm::scale(glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0, 1, 0)), glm::vec3(2, 3, 4))};
    s.materials.resize(2);
    s.materials[0].baseColor = glm::vec4(0.1f, 0.2f, 0.3f, 1.0f);
    s.materials[1].texture = 0;
    s.drawItems = {DrawItem{0, 3, 0, 1, 0}};
    const auto t = transformRecords(s);
    const glm::mat3 n = glm::transpose(glm::inverse(glm::mat3(s.transforms[0])));
    ASSERT_EQ(t.size(), 1u);
    EXPECT_EQ(t[0].model, s.transforms[0]);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(glm::vec3(t[0].normal[c]), n[c]);
    const auto m = materialRecords(s);
    EXPECT_EQ(m[0].baseColor, s.materials[0].baseColor);
    EXPECT_EQ(m[0].hasTexture, 0u);
    EXPECT_EQ(m[1].hasTexture, 1u);
    const auto d = drawRecords(s);
    EXPECT_EQ(d[0].transform, 0u);
    EXPECT_EQ(d[0].material, 1u);
}

}  // namespace
}  // namespace vfc
