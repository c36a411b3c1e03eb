#include "ui/stats_history.h"

#include <gtest/gtest.h>

namespace vfc {
namespace {

TEST(StatsHistory, EmptyHasZeroStatistics) {
    const StatsHistory h(4);
    EXPECT_EQ(h.size(), 0u);
    EXPECT_DOUBLE_EQ(h.latest(), 0.0);
    EXPECT_DOUBLE_EQ(h.mean(), 0.0);
    EXPECT_DOUBLE_EQ(h.p95(), 0.0);
    EXPECT_TRUE(h.ordered().empty());
}

TEST(StatsHistory, KeepsTheNewestValuesOldestFirst) {
    StatsHistory h(3);
    for (double v : {1.0, 2.0, 3.0, 4.0, 5.0}) h.push(v);
    EXPECT_EQ(h.size(), 3u);
    EXPECT_EQ(h.ordered(), (std::vector<float>{3.0f, 4.0f, 5.0f}));
    EXPECT_DOUBLE_EQ(h.latest(), 5.0);
    EXPECT_DOUBLE_EQ(h.mean(), 4.0);
}

TEST(StatsHistory, P95IsTheNearestRank) {
    StatsHistory h(100);
    for (int i = 1; i <= 100; ++i) h.push(i);  // pushed in order, so the ring wraps nothing
    EXPECT_DOUBLE_EQ(h.p95(), 95.0);
    h.push(1000.0);  // wraps: 2..100 and 1000
    EXPECT_DOUBLE_EQ(h.p95(), 96.0);
    EXPECT_DOUBLE_EQ(h.latest(), 1000.0);
}

TEST(StatsHistory, ClearStartsAgain) {
    StatsHistory h(3);
    h.push(7.0);
    h.clear();
    EXPECT_EQ(h.size(), 0u);
    h.push(2.0);
    EXPECT_EQ(h.ordered(), std::vector<float>{2.0f});
}

TEST(NearestRankQuantile, OfASmallSet) {
    std::vector<float> v{4.0f, 1.0f, 3.0f, 2.0f};
    EXPECT_DOUBLE_EQ(nearestRankQuantile(v, 0.75), 3.0);
    EXPECT_DOUBLE_EQ(nearestRankQuantile(v, 1.0), 4.0);
    EXPECT_DOUBLE_EQ(nearestRankQuantile(v, 0.01), 1.0);
    std::vector<float> none;
    EXPECT_DOUBLE_EQ(nearestRankQuantile(none, 0.5), 0.0);
}

}  // namespace
}  // namespace vfc
