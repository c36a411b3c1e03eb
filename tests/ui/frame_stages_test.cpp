#include "ui/frame_stages.h"

#include <gtest/gtest.h>

#include <numeric>
#include <string_view>

namespace vfc {
namespace {

TEST(StageSplit, StagesAddUpToTheFrameTime) {
    FrameTimes t;
    t.frameMs = 40.0;
    t.cullMs = 0.02;
    t.occlusionMs = 3.5;
    t.submitMs = 18.0;
    t.uiMs = 6.0;
    t.swapMs = 12.0;
    const auto s = stageSplit(t);
    EXPECT_DOUBLE_EQ(s[0], 0.02);
    EXPECT_DOUBLE_EQ(s[1], 3.5);
    EXPECT_DOUBLE_EQ(s[2], 18.0);
    EXPECT_DOUBLE_EQ(s[4], 12.0);
    EXPECT_NEAR(s[5], 40.0 - 39.52, 1e-12);
    EXPECT_NEAR(std::accumulate(s.begin(), s.end(), 0.0), 40.0, 1e-12);
}

TEST(StageSplit, OcclusionSitsBetweenCullAndSubmit) {
    // The stack's order is the pipeline's: cull, then occlusion, then drawing.
    ASSERT_EQ(kFrameStageCount, 6u);
    EXPECT_EQ(std::string_view(kFrameStageNames[0]), "cull");
    EXPECT_EQ(std::string_view(kFrameStageNames[1]), "occlusion");
    EXPECT_EQ(std::string_view(kFrameStageNames[2]), "submit");
    EXPECT_EQ(std::string_view(kFrameStageNames[5]), "other");
}

TEST(StageSplit, TheRestIsNeverNegative) {
    FrameTimes t;  // timers read apart
    t.frameMs = 10.0;
    t.cullMs = 1.0;
    t.occlusionMs = 0.5;
    t.submitMs = 5.0;
    t.uiMs = 2.0;
    t.swapMs = 2.0;
    EXPECT_DOUBLE_EQ(stageSplit(t)[5], 0.0);
}

TEST(FrameStageHistories, GpuTimeOnlyWhenMeasured) {
    FrameStageHistories h;
    FrameTimes t;
    t.frameMs = 10.0;
    t.cullMs = 1.0;
    t.occlusionMs = 1.5;
    t.submitMs = 2.0;
    h.push(t);
    t.gpuMs = 7.5;
    h.push(t);
    for (const StatsHistory& s : h.stage) EXPECT_EQ(s.size(), 2u);
    EXPECT_EQ(h.gpu.size(), 1u);
    EXPECT_DOUBLE_EQ(h.gpu.latest(), 7.5);
    EXPECT_DOUBLE_EQ(h.stage[1].latest(), 1.5);
    EXPECT_DOUBLE_EQ(h.stage[2].latest(), 2.0);
}

}  // namespace
}  // namespace vfc
