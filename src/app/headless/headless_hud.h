#pragma once
// The stats overlay of the viewer (ui/stats_overlay) drawn into headless frames, only when asked
// (--hud): Dear ImGui without a platform backend (the display size is set by hand), rendered by
// the OpenGL3 backend into whatever framebuffer is bound, through the same loader as the scene.

#include "vfc/cull/culler.h"
#include "gl/renderer.h"

#include <string>

namespace vfc {

class HeadlessHud {
public:
    HeadlessHud(int width, int height);
    ~HeadlessHud();
    HeadlessHud(const HeadlessHud&) = delete;
    HeadlessHud& operator=(const HeadlessHud&) = delete;

    // Draws the overlay for one frame over the bound framebuffer.
    void draw(const std::string& cullerSpec, const CullStats& stats, const DrawCounters& draw, double frameMs,
              uint64_t sceneTriangles, size_t sceneDrawItems);

private:
    int width_, height_;
};

}  // namespace vfc
