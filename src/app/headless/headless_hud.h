#pragma once
// The stats overlay of the viewer (ui/stats_overlay) drawn into headless frames, only when asked
// (--hud): Dear ImGui without a platform backend (the display size is set by hand), rendered by
// the OpenGL3 backend into whatever framebuffer is bound, through the same loader as the scene.

#include "app/headless/capture_report.h"
#include "vfc/cull/culler.h"
#include "gl/renderer.h"

#include <string>
#include <string_view>

namespace vfc {

class HeadlessHud {
public:
    HeadlessHud(int width, int height);
    ~HeadlessHud();
    HeadlessHud(const HeadlessHud&) = delete;
    HeadlessHud& operator=(const HeadlessHud&) = delete;

    // Draws the overlay for one frame over the bound framebuffer.
    // One frame's overlay: the culler and occluder, the record's counters and times, the leaves
    // drawn (what the occluder kept).
    void draw(const std::string& cullerSpec, const std::string& occlusionSpec, std::string_view submitMode,
              const FrameRecord& record, uint64_t leavesDrawn, uint64_t sceneTriangles, size_t sceneDrawItems);

private:
    int width_, height_;
};

}  // namespace vfc
