// Output file templates: {frame}, {frame:NN} and {culler} expand, malformed ones are refused.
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
}

}  // namespace
}  // namespace vfc
