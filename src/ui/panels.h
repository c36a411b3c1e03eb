#pragma once
// The ImGui panels and overlays, one file each. Each draws from the model and appends what the
// user asked for to `out`; call between ImGui::NewFrame and ImGui::Render.

#include "ui/ui_model.h"

namespace vfc {

// The side bar holding the collapsible panels below (hidden with the backtick key). Its width
// (ImGui units) starts at the default and the user may drag it within the limits; it records
// itself as "sidebar" in the model's layout.
inline constexpr float kSidebarDefaultWidth = 320.0f, kSidebarMinWidth = 240.0f;
inline constexpr float kSidebarMaxFraction = 0.6f;  // of the window's width
void drawSidebar(const UiModel& m, CommandQueue& out);

void drawCullingPanel(const UiModel& m, CommandQueue& out);
void drawStatsPanel(const UiModel& m, CommandQueue& out);
void drawComparePanel(const UiModel& m, CommandQueue& out);
void drawScenePanel(const UiModel& m, CommandQueue& out);
void drawCameraPanel(const UiModel& m, CommandQueue& out);

// While a scene is opened in the background: "loading FILE... (s)" and a moving bar (the Scene
// panel and the load notice share it).
void drawLoadProgress(const UiModel& m);
void drawLoadError(const UiModel& m);  // the last failed open, wrapped, in red
// Over the scene, even with the panels hidden: the load in progress, or a failed open.
void drawLoadNotice(const UiModel& m);

// F1: every key binding. F2: the stats overlay in its current mode.
void drawHelpOverlay(const UiModel& m, CommandQueue& out);
void drawStatsOverlay(const UiModel& m);

}  // namespace vfc
