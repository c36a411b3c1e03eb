#include "ui/plot_scale.h"

#include <gtest/gtest.h>

namespace vfc {
namespace {

TEST(NiceCeiling, PicksTheNextNiceNumberInAnyDecade) {
    EXPECT_DOUBLE_EQ(niceCeiling(0.9), 1.0);
    EXPECT_DOUBLE_EQ(niceCeiling(1.0), 1.0);
    EXPECT_DOUBLE_EQ(niceCeiling(1.1), 1.5);
    EXPECT_DOUBLE_EQ(niceCeiling(20.0), 20.0);  // exact steps stay
    EXPECT_DOUBLE_EQ(niceCeiling(20.5), 30.0);
    EXPECT_DOUBLE_EQ(niceCeiling(41.0), 50.0);
    EXPECT_DOUBLE_EQ(niceCeiling(81.0), 100.0);
    EXPECT_NEAR(niceCeiling(0.0123), 0.015, 1e-12);
    EXPECT_DOUBLE_EQ(niceCeiling(5500.0), 6000.0);
}

TEST(NiceCeiling, EmptyOrInvalidDataGetsUnitScale) {
    EXPECT_DOUBLE_EQ(niceCeiling(0.0), 1.0);
    EXPECT_DOUBLE_EQ(niceCeiling(-3.0), 1.0);
    EXPECT_DOUBLE_EQ(niceCeiling(std::numeric_limits<double>::infinity()), 1.0);
}

TEST(NextPlotScale, StartsAboveThePeakWithHeadroom) {
    // 14 us of culling: 17.5 with headroom, so 20, not the old fixed 500.
    EXPECT_DOUBLE_EQ(nextPlotScale(0.0, 14.0), 20.0);
    EXPECT_LE(14.0 / nextPlotScale(0.0, 14.0), 1.0 / kPlotHeadroom);
}

TEST(NextPlotScale, GrowsAtOnce) {
    EXPECT_DOUBLE_EQ(nextPlotScale(20.0, 17.0), 30.0);
}

TEST(NextPlotScale, DoesNotJumpBackForAPeakJustBelowAStep) {
    // 30 was chosen for a peak of 17; the peak dropping to 15.5 (19.4 with headroom, which would
    // fit 20) keeps 30: a peak wobbling around a step must not flip the scale every frame.
    EXPECT_DOUBLE_EQ(nextPlotScale(30.0, 15.5), 30.0);
    double scale = 0.0;
    for (double peak : {15.5, 16.5, 15.5, 16.5, 15.5}) scale = nextPlotScale(scale, peak);
    EXPECT_DOUBLE_EQ(scale, 30.0);
}

TEST(NextPlotScale, ShrinksWhenTheDataFitsWellBelow) {
    EXPECT_DOUBLE_EQ(nextPlotScale(500.0, 40.0), 50.0);
    EXPECT_DOUBLE_EQ(nextPlotScale(30.0, 10.0), 15.0);
}

TEST(PlotPeak, IsTheMaximumOfOrdinaryData) {
    EXPECT_DOUBLE_EQ(plotPeak({}), 0.0);
    EXPECT_DOUBLE_EQ(plotPeak({3.0f, 5.0f, 4.0f, 6.0f}), 6.0);
}

TEST(PlotPeak, ClipsWarmUpFramesThatWouldFlattenTheCurve) {
    std::vector<float> frames(80, 40.0f);
    for (int i = 0; i < 10; ++i) frames[i] = 300.0f;  // shaders and uploads on the first frames
    EXPECT_DOUBLE_EQ(plotPeak(frames), 80.0);
}

}  // namespace
}  // namespace vfc
