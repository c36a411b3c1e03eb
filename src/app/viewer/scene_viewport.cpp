#include "app/viewer/scene_viewport.h"

#include <algorithm>

namespace vfc {

SceneViewport sceneViewport(int fbWidth, int fbHeight, int sidebarWidth) {
    const int width = std::max(1, fbWidth), height = std::max(1, fbHeight);
    const int left = std::clamp(sidebarWidth, 0, width - 1);
    return {left, 0, width - left, height};
}

}  // namespace vfc
