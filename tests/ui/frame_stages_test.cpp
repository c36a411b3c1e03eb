#include "ui/frame_stages.h"

#include <gtest/gtest.h>

#include <numeric>

namespace vfc {
namespace {

TEST(StageSplit, StagesAddUpToTheFrameTime) {
    const FrameTimes t{40.0, 0.02, 18.0, 6.0, 12.0, std::nullopt};
    const auto s = stageSplit(t);
    EXPECT_DOUBLE_EQ(s[0], 0.02);
    EXPECT_DOUBLE_EQ(s[3], 12.0);
    EXPECT_NEAR(s[4], 40.0 - 36.02, 1e-12);
    EXPECT_NEAR(std::accumulate(s.begin(), s.end(), 0.0), 40.0, 1e-12);
}

TEST(StageSplit, TheRestIsNeverNegative) {
    const auto s = stageSplit({10.0, 1.0, 5.0, 2.0, 2.5, std::nullopt});  // timers read apart
    EXPECT_DOUBLE_EQ(s[4], 0.0);
}

TEST(FrameStageHistories, GpuTimeOnlyWhenMeasured) {
    FrameStageHistories h;
    h.push({10.0, 1.0, 2.0, 3.0, 4.0, std::nullopt});
    h.push({10.0, 1.0, 2.0, 3.0, 4.0, 7.5});
    for (const StatsHistory& s : h.stage) EXPECT_EQ(s.size(), 2u);
    EXPECT_EQ(h.gpu.size(), 1u);
    EXPECT_DOUBLE_EQ(h.gpu.latest(), 7.5);
    EXPECT_DOUBLE_EQ(h.stage[1].latest(), 2.0);
}

}  // namespace
}  // namespace vfc
