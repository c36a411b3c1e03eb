#include "ui/frame_stages.h"

#include <algorithm>

namespace vfc {

std::array<double, kFrameStageCount> stageSplit(const FrameTimes& t) {
    const double measured = t.cullMs + t.occlusionMs + t.submitMs + t.uiMs + t.swapMs;
    return {t.cullMs, t.occlusionMs, t.submitMs, t.uiMs, t.swapMs, std::max(0.0, t.frameMs - measured)};
}

void FrameStageHistories::push(const FrameTimes& t) {
    const auto split = stageSplit(t);
    for (size_t i = 0; i < kFrameStageCount; ++i) stage[i].push(split[i]);
    if (t.gpuMs) gpu.push(*t.gpuMs);
}

}  // namespace vfc
