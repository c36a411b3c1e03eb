#include "camera/path_sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "camera/orientation.h"

namespace vfc {
namespace {

CameraPath unevenPath() {
    CameraPath p;
    p.keys.push_back({0.0, {{0, 0, 0}, orientationFromYawPitch(0, 0)}, {}});
    p.keys.push_back({0.3, {{1, 0, 0}, orientationFromYawPitch(0.5, 0.1)}, {}});
    p.keys.push_back({2.0, {{9, 0, 0}, orientationFromYawPitch(1.5, -0.2)}, {}});
    return p;
}

TEST(PathSampling, EvenlySpacedAndHitsEndpoints) {
    const CameraPath path = unevenPath();
    for (auto interp : {PositionInterpolation::Linear, PositionInterpolation::CatmullRom}) {
        const CameraPath s = samplePath(path, 21, interp);
        ASSERT_EQ(s.keys.size(), 21u);
        EXPECT_EQ(s.keys.front().pose, path.keys.front().pose);
        EXPECT_EQ(s.keys.back().pose, path.keys.back().pose);
        EXPECT_EQ(s.keys.front().t, 0.0);
        EXPECT_EQ(s.keys.back().t, 2.0);
        for (size_t i = 1; i < s.keys.size(); ++i)
            EXPECT_NEAR(s.keys[i].t - s.keys[i - 1].t, 0.1, 1e-12);
    }
}

TEST(PathSampling, LinearInterpolationAndSlerp) {
    const CameraPath path = unevenPath();
    const Keyframe k = samplePathAt(path, 1.15);  // halfway between keys 1 and 2
    EXPECT_NEAR(k.pose.position.x, 5.0, 1e-12);
    const double a = rotationAngle(path.keys[1].pose.orientation, k.pose.orientation);
    const double b = rotationAngle(k.pose.orientation, path.keys[2].pose.orientation);
    EXPECT_NEAR(a, b, 1e-12);
    EXPECT_NEAR(glm::length(k.pose.orientation), 1.0, 1e-15);
    // Clamped outside the time range.
    EXPECT_EQ(samplePathAt(path, -1.0).pose, path.keys.front().pose);
    EXPECT_EQ(samplePathAt(path, 5.0).pose, path.keys.back().pose);
}

TEST(PathSampling, CatmullRomPassesThroughKeysAndKeepsStillSpansStill) {
    CameraPath path = unevenPath();
    path.keys.push_back(
        {3.0, {{9, 0, 0}, orientationFromYawPitch(2.5, -0.2)}, {}});  // turn in place
    EXPECT_EQ(samplePathAt(path, 0.3, PositionInterpolation::CatmullRom).pose, path.keys[1].pose);
    const Keyframe k = samplePathAt(path, 2.5, PositionInterpolation::CatmullRom);
    EXPECT_EQ(k.pose.position, path.keys[2].pose.position);  // bit-identical, not just close
}

TEST(PathSampling, SamplingAtOwnKeyTimesReturnsKeysExactly) {
    CameraPath path;
    for (int i = 0; i < 300; ++i)
        path.keys.push_back(
            {i / 30.0,
             {{i * 0.1, std::sin(i * 0.1), 0}, orientationFromYawPitch(i * 0.01, 0)},
             {}});
    const CameraPath s = samplePath(path, 300);
    for (size_t i = 0; i < path.keys.size(); ++i) EXPECT_EQ(s.keys[i].pose, path.keys[i].pose) << i;
    const CameraPath byStep = samplePathByStep(path, 1.0 / 30.0);
    ASSERT_EQ(byStep.keys.size(), 300u);
    for (size_t i = 0; i < path.keys.size(); ++i)
        EXPECT_EQ(byStep.keys[i].pose, path.keys[i].pose) << i;
}

TEST(PathSampling, PureSpansStayPure) {
    CameraPath path;
    const glm::dquat q = orientationFromYawPitch(0.3, 0.2);
    const glm::dvec3 p(1.25, 2.5, -3.75);
    path.keys.push_back({0.0, {p, q}, {}});
    path.keys.push_back({1.0, {{4, 5, 6}, q}, {}});  // translation
    path.keys.push_back(
        {2.0, {{4, 5, 6}, q * glm::angleAxis(0.8, glm::dvec3(0, 1, 0))}, {}});  // rotation
    const CameraPath s = samplePath(path, 37);
    for (const Keyframe& k : s.keys) {
        if (k.t <= 1.0) {
            EXPECT_EQ(k.pose.orientation, q);
        }
        if (k.t >= 1.0) {
            EXPECT_EQ(k.pose.position, glm::dvec3(4, 5, 6));
        }
        if (k.t > 1.0 && k.t < 2.0) {
            // The interpolated relative rotation is still about the camera's y axis.
            const glm::dquat rel = glm::conjugate(q) * k.pose.orientation;
            EXPECT_LT(std::hypot(rel.x, rel.z), 1e-15);
        }
    }
}

TEST(PathSampling, FovInterpolates) {
    CameraPath path = unevenPath();
    path.keys[1].fovY = 1.0;
    path.keys[2].fovY = 2.0;
    EXPECT_NEAR(*samplePathAt(path, 1.15).fovY, 1.5, 1e-12);
    EXPECT_EQ(*samplePathAt(path, 0.1).fovY, 1.0);  // only one neighbour has one
}

TEST(PathSampling, ArcLengthResamplingGivesConstantSpeed) {
    const CameraPath path = unevenPath();  // 1 unit in 0.3 s, then 8 units in 1.7 s
    const CameraPath s = resampleByArcLength(path, 10);
    ASSERT_EQ(s.keys.size(), 10u);
    EXPECT_EQ(s.keys.front().pose, path.keys.front().pose);
    EXPECT_EQ(s.keys.back().pose, path.keys.back().pose);
    for (size_t i = 1; i < s.keys.size(); ++i) {
        EXPECT_NEAR(glm::length(s.keys[i].pose.position - s.keys[i - 1].pose.position), 1.0, 1e-12);
        EXPECT_NEAR(s.keys[i].t - s.keys[i - 1].t, 2.0 / 9.0, 1e-12);
    }
}

TEST(PathSampling, ArcLengthCanWeighTurnsInPlace) {
    CameraPath path;
    path.keys.push_back({0.0, {{0, 0, 0}, orientationFromYawPitch(0, 0)}, {}});
    path.keys.push_back(
        {1.0, {{0, 0, 0}, orientationFromYawPitch(1.0, 0)}, {}});  // turn 1 rad on the spot
    path.keys.push_back({5.0, {{1, 0, 0}, orientationFromYawPitch(1.0, 0)}, {}});  // walk 1 unit
    const CameraPath s = resampleByArcLength(path, 5, 1.0);  // 1 rad counts as 1 unit
    EXPECT_NEAR(rotationAngle(s.keys[0].pose.orientation, s.keys[1].pose.orientation), 0.5, 1e-12);
    EXPECT_EQ(s.keys[2].pose, path.keys[1].pose);
    EXPECT_NEAR(s.keys[3].pose.position.x, 0.5, 1e-12);
}

}  // namespace
}  // namespace vfc
