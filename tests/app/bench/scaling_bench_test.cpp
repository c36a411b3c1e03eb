// The scaling study's measurement (app/bench/scaling_bench.h): binding the cullers a group at a
// time, as it does for the largest scenes, gives every culler's row once, in the order asked for,
// with the same counters as binding them all at once.
#include "app/bench/scaling_bench.h"

#include <gtest/gtest.h>

namespace vfc {
namespace {

const std::vector<std::string> kSpecs = {"none",          "clip-aabb",  "vfc-aabb:pc", "simd-aabb", "wide8-aabb",
                                         "flat-aabb",     "vfc-sphere", "frontier-aabb"};

TEST(ScalingBench, GroupedBindingReportsEveryCullerOnceWithTheSameCounters) {
    ScalingPoint whole, grouped;
    ASSERT_FALSE(measureScalingPoint(ScalingFamily::City, 1000, 1, 6, 1, kSpecs, whole));
    ASSERT_FALSE(measureScalingPoint(ScalingFamily::City, 1000, 1, 6, 1, kSpecs, grouped, /*groupedAboveNodes=*/0));
    EXPECT_EQ(whole.groups, 1);
    // Seven cullers besides the reference, five per group (the reference joins each).
    EXPECT_EQ(grouped.groups, 2);
    ASSERT_EQ(grouped.cell.variants.size(), kSpecs.size());
    for (size_t i = 0; i < kSpecs.size(); ++i) {
        const VariantMeasurement& g = grouped.cell.variants[i];
        const VariantMeasurement& w = whole.cell.variants[i];
        EXPECT_EQ(g.spec, kSpecs[i]);
        EXPECT_EQ(g.totals.nodesVisited, w.totals.nodesVisited) << g.spec;
        EXPECT_EQ(g.totals.visibleLeaves, w.totals.visibleLeaves) << g.spec;
        EXPECT_EQ(g.pathMicros.size(), 1u) << g.spec;
    }
    EXPECT_EQ(grouped.cell.leaves, 800u);
}

TEST(ScalingBench, WithoutTheReferenceTheGroupsAreFullAndEveryCullerStillOnce) {
    const std::vector<std::string> specs = {"clip-aabb", "vfc-aabb", "wide8-aabb", "flat-aabb", "vfc-sphere", "vfc-obb",
                                            "frontier-aabb"};
    ScalingPoint grouped;
    ASSERT_FALSE(measureScalingPoint(ScalingFamily::RandomBoxes, 500, 2, 4, 1, specs, grouped, 0));
    EXPECT_EQ(grouped.groups, 2);  // six, then one
    ASSERT_EQ(grouped.cell.variants.size(), specs.size());
    for (size_t i = 0; i < specs.size(); ++i) EXPECT_EQ(grouped.cell.variants[i].spec, specs[i]);
}

}  // namespace
}  // namespace vfc
