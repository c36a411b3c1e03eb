#pragma once
// The part of the window the scene is drawn into: right of the side bar, full height. Both the
// GL viewport and the projection's aspect come from it, so nothing is drawn under the panels and
// the view is not stretched. No GL here, so it is testable on its own.

namespace vfc {

struct SceneViewport {
    int x = 0, y = 0, width = 1, height = 1;  // framebuffer pixels; y = 0 is the bottom (as glViewport)
    [[nodiscard]] double aspect() const { return static_cast<double>(width) / height; }
};

// At least one pixel wide and high, whatever the side bar's width.
[[nodiscard]] SceneViewport sceneViewport(int fbWidth, int fbHeight, int sidebarWidth);

}  // namespace vfc
