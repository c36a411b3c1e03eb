#pragma once
// Where a frame's time goes, for the stacked plot: the stages the viewer loop times, bottom of the
// stack first. They are wall-clock CPU times and add up to the frame time ("other" is the rest:
// input, commands, debug lines, screenshots). GPU time overlaps them, so it is kept apart and
// only where real timer queries exist. No ImGui here, so it is testable on its own.

#include "ui/stats_history.h"

#include <array>
#include <cstddef>
#include <optional>

namespace vfc {

// Bottom of the stack first.
inline constexpr size_t kFrameStageCount = 6;
inline constexpr const char* kFrameStageNames[kFrameStageCount] = {"cull", "occlusion", "submit", "ui", "swap", "other"};

struct FrameTimes {
    double frameMs = 0.0;
    double cullMs = 0.0;       // both cullers, when comparing
    double occlusionMs = 0.0;  // the occlusion stage (its depth pass and read-back included)
    double submitMs = 0.0;  // issuing the scene's draw calls
    double uiMs = 0.0;      // building and drawing the panels
    double swapMs = 0.0;    // swapBuffers: waiting for the frame to be presented
    std::optional<double> gpuMs;
};

// The stacked stages of one frame; "other" is never negative (timer rounding).
[[nodiscard]] std::array<double, kFrameStageCount> stageSplit(const FrameTimes& t);

struct FrameStageHistories {
    std::array<StatsHistory, kFrameStageCount> stage;
    StatsHistory gpu;  // empty without timer queries
    void push(const FrameTimes& t);
    void clear() {
        for (StatsHistory& h : stage) h.clear();
        gpu.clear();
    }
};

}  // namespace vfc
