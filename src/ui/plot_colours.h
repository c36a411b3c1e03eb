#pragma once
// Curve colours shared by the Stats and Compare panels (one measurement, one colour everywhere),
// chosen apart from ImGui's dark theme, the budget lines and each other so that the screenshot
// tests can find each curve by its colour.

#include "ui/frame_stages.h"

#include <cstdint>

namespace vfc {

inline constexpr uint32_t kFrameRgb = 0xffd200;    // frame time, also the total of the stacked stages
inline constexpr uint32_t kCullRgb = 0x46c8ff;     // the culler's time
inline constexpr uint32_t kCompareRgb = 0xff6ec8;  // the second culler's time
inline constexpr uint32_t kGpuRgb = 0xff6ec8;      // GPU time, a line over the stacked CPU stages
inline constexpr uint32_t kOcclusionRgb = 0x3c64dc;  // the occlusion stage's time
inline constexpr uint32_t kStageRgb[kFrameStageCount] = {kCullRgb, kOcclusionRgb, 0x5ac85a, 0xaa78e6, 0xf08c32,
                                                         0x828282};

}  // namespace vfc
