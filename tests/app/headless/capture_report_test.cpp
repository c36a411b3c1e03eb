// The capture's GL-free arithmetic: timing distributions and the image comparison behind
// --reference.
#include "app/headless/capture_report.h"
#include "app/headless/image_compare.h"

#include <gtest/gtest.h>

#include <vector>

namespace vfc {
namespace {

TEST(Distribution, MeanMedianP95) {
    std::vector<double> v;
    for (int i = 1; i <= 20; ++i) v.push_back(i);
    const Distribution d = distributionOf(v);
    EXPECT_DOUBLE_EQ(d.mean, 10.5);
    EXPECT_DOUBLE_EQ(d.median, 10.5);
    EXPECT_DOUBLE_EQ(d.p95, 19);
    EXPECT_DOUBLE_EQ(d.min, 1);
    EXPECT_DOUBLE_EQ(d.max, 20);
}

TEST(ImageCompare, CountsPixelsBeyondTheTolerance) {
    Image a{2, 1, {10, 10, 10, 255, 10, 10, 10, 255}}, b = a;
    b.rgba[0] = 13;
    EXPECT_EQ(compareImages(a, b, 3).differing, 0u);
    EXPECT_EQ(compareImages(a, b, 2).differing, 1u);
    EXPECT_DOUBLE_EQ(compareImages(a, b, 2).fraction(), 0.5);
    EXPECT_FALSE(compareImages(a, Image{1, 1, {0, 0, 0, 0}}, 0).sameSize);
}

}  // namespace
}  // namespace vfc
