#include "app/headless/headless_hud.h"

#include "ui/panels.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

namespace vfc {

HeadlessHud::HeadlessHud(int width, int height) : width_(width), height_(height) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // nothing written next to the frames
    io.DisplaySize = ImVec2(static_cast<float>(width_), static_cast<float>(height_));
    io.DeltaTime = 1.0f / 30.0f;
    ImGui::StyleColorsDark();
    ImGui_ImplOpenGL3_Init("#version 330");
}

HeadlessHud::~HeadlessHud() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext();
}

void HeadlessHud::draw(const std::string& cullerSpec, const std::string& occlusionSpec, std::string_view submitMode,
                       const FrameRecord& record, uint64_t leavesDrawn, uint64_t sceneTriangles, size_t sceneDrawItems) {
    UiModel m;
    m.cullerSpec = cullerSpec;
    m.stats = record.cull;
    m.occlusionSpec = occlusionSpec;
    m.occlusion = record.occlusion;
    m.leavesDrawn = leavesDrawn;
    m.submitMode = std::string(submitMode);
    m.drawCalls = record.draw.drawCalls;
    m.drawCommands = record.draw.commands;
    m.trianglesDrawn = record.draw.triangles;
    m.submitMs = record.draw.submitMs;
    m.frameMs = record.frameMs;
    m.scene.triangles = sceneTriangles;
    m.scene.drawItems = sceneDrawItems;
    // Auto-sized windows take their size from the previous ImGui frame, and every captured frame
    // must be complete on its own: lay the overlay out once, then draw it.
    for (int pass = 0; pass < 2; ++pass) {
        ImGui_ImplOpenGL3_NewFrame();
        ImGui::NewFrame();
        m.overlay = OverlayMode::Counts;  // frame time, culling counters, culler
        drawStatsOverlay(m);
        ImGui::Render();
    }
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace vfc
