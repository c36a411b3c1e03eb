// Output file templates: {frame}, {frame:NN}, {culler} and {occlusion} expand, malformed ones are refused.
#include "app/common/output_template.h"

#include <gtest/gtest.h>

namespace vfc {
namespace {

TEST(OutputTemplate, ExpandsFrameAndCuller) {
    std::string error;
    const auto t = parseOutputTemplate("out/{culler}/f{frame:05}-{frame}.png", error);
    ASSERT_TRUE(t) << error;
    EXPECT_TRUE(t->hasFrame);
    EXPECT_TRUE(t->hasCuller);
    EXPECT_EQ(expandOutputTemplate(*t, 42, "vfc-aabb:pc,oct"), "out/vfc-aabb_pc+oct/f00042-42.png");
    EXPECT_FALSE(parseOutputTemplate("a{frames}.png", error));
    EXPECT_FALSE(parseOutputTemplate("a{frame:x}.png", error));
    EXPECT_FALSE(parseOutputTemplate("a{frame.png", error));
    EXPECT_FALSE(t->hasOcclusion);
}

TEST(OutputTemplate, ExpandsTheOccluder) {
    std::string error;
    const auto t = parseOutputTemplate("out/{culler}/{occlusion}/{frame}.png", error);
    ASSERT_TRUE(t) << error;
    EXPECT_TRUE(t->hasOcclusion);
    EXPECT_EQ(expandOutputTemplate(*t, 3, "simd-aabb", "hiz:gpu"), "out/simd-aabb/hiz_gpu/3.png");
    EXPECT_EQ(expandOutputTemplate(*t, 3, "simd-aabb"), "out/simd-aabb/none/3.png");
}

}  // namespace
}  // namespace vfc
