#pragma once
// The vertical scale of a history plot: a "nice" number (1, 1.5, 2, 3, 4, 5, 6 or 8 times a power
// of ten) above the recent peak, with headroom so the peak is not glued to the top. No ImGui
// here, so it is testable on its own.

#include <vector>

namespace vfc {

// Headroom over the window's peak: the peak sits at most at 80 % of the plot height.
inline constexpr double kPlotHeadroom = 1.25;

// The value the scale must show: the window's maximum, unless that is an outlier above twice the
// third quartile, which is then clipped at the top of the plot instead of flattening the rest.
// Outliers are the first frames (shaders, uploads) and scheduling hiccups; the third quartile
// rather than a higher percentile because a 90-frame window may start with 15 warm-up frames.
// 0 when empty.
[[nodiscard]] double plotPeak(std::vector<float> values);

// The smallest nice number >= v; 1 for v <= 0 (an empty history).
[[nodiscard]] double niceCeiling(double v);

// The scale to use this frame, given last frame's (0: none yet) and the window's plotPeak. It
// grows at once when the data no longer fits, but shrinks only when 1.5 times the peak would
// fit a smaller scale too, so a peak that hovers around a step does not make the
// plot jump every frame.
[[nodiscard]] double nextPlotScale(double current, double peak);

}  // namespace vfc
