#include "app/viewer/scene_viewport.h"

#include <gtest/gtest.h>

namespace vfc {
namespace {

TEST(SceneViewport, IsTheWindowRightOfTheSidebar) {
    const SceneViewport v = sceneViewport(1280, 720, 320);
    EXPECT_EQ(v.x, 320);
    EXPECT_EQ(v.y, 0);
    EXPECT_EQ(v.width, 960);
    EXPECT_EQ(v.height, 720);
    EXPECT_DOUBLE_EQ(v.aspect(), 960.0 / 720.0);
}

TEST(SceneViewport, IsTheWholeWindowWithoutPanels) {
    const SceneViewport v = sceneViewport(640, 360, 0);
    EXPECT_EQ(v.x, 0);
    EXPECT_EQ(v.width, 640);
    EXPECT_DOUBLE_EQ(v.aspect(), 640.0 / 360.0);
}

TEST(SceneViewport, NeverDegenerate) {
    const SceneViewport wide = sceneViewport(300, 200, 500);  // a side bar wider than the window
    EXPECT_EQ(wide.x, 299);
    EXPECT_EQ(wide.width, 1);
    const SceneViewport none = sceneViewport(0, 0, 0);  // minimized
    EXPECT_EQ(none.width, 1);
    EXPECT_EQ(none.height, 1);
}

}  // namespace
}  // namespace vfc
