#include "ui/ui_layout.h"

#include <gtest/gtest.h>

namespace vfc {
namespace {

TEST(UiLayout, FormatsAndParsesBack) {
    UiLayout l;
    l.add({"scene", 320, 0, 320, 360, std::nullopt});
    l.add({"plot.frame_ms", 8, 250, 296, 56, 0xffd200});
    const std::string text = formatUiLayout(l);
    EXPECT_NE(text.find("scene 320 0 320 360\n"), std::string::npos);
    EXPECT_NE(text.find("plot.frame_ms 8 250 296 56 ffd200\n"), std::string::npos);
    std::string error;
    const auto back = parseUiLayout(text, error);
    ASSERT_TRUE(back) << error;
    ASSERT_EQ(back->rects.size(), 2u);
    const UiRect* plot = back->find("plot.frame_ms");
    ASSERT_NE(plot, nullptr);
    EXPECT_EQ(plot->h, 56);
    EXPECT_EQ(plot->curveRgb, 0xffd200u);
    EXPECT_FALSE(back->find("scene")->curveRgb);
    EXPECT_EQ(back->find("sidebar"), nullptr);
}

TEST(UiLayout, RejectsMalformedLines) {
    std::string error;
    EXPECT_FALSE(parseUiLayout("scene 1 2 3\n", error));
    EXPECT_NE(error.find("line 1"), std::string::npos);
    EXPECT_FALSE(parseUiLayout("# c\nplot.x 1 2 3 4 12345g\n", error));
    EXPECT_NE(error.find("line 2"), std::string::npos);
    EXPECT_FALSE(parseUiLayout("scene 1 2 -3 4\n", error));
}

}  // namespace
}  // namespace vfc
