#include "cull/temporal_coherence.h"

#include <gtest/gtest.h>

namespace vfc {
namespace {

Frustum frameAt(const CameraPose& pose, const Projection& p = Projection::perspective(1.0, 1.5, 0.1, 100)) {
    Frustum f;
    EXPECT_FALSE(makeFrustum(pose, p, 50.0f, f));
    return f;
}

TEST(TemporalCoherence, RotationBoundsOfASymmetricFrustum) {
    const double fovY = 1.0, aspect = 1.5;
    const Frustum f = frameAt(CameraPose{{1, 2, 3}, glm::angleAxis(0.4, glm::dvec3(0, 0, 1))},
                              Projection::perspective(fovY, aspect, 0.1, 100));
    const RotationBounds b = rotationBoundsOf(f);
    EXPECT_NEAR(b.verticalOpening, fovY, 1e-12);
    EXPECT_NEAR(b.horizontalOpening, 2 * std::atan(aspect * std::tan(fovY / 2)), 1e-12);
    // Every far corner is equally far from the eye of a symmetric frustum.
    EXPECT_NEAR(b.farCornerDistance, glm::length(f.exactCorners[7] - f.pose.position), 1e-9);
    EXPECT_NEAR(b.farCornerDistance, glm::length(f.exactCorners[4] - f.pose.position), 1e-9);
    EXPECT_GT(b.farCornerDistance, 100.0);
}

TEST(TemporalCoherence, ClassifiesPureMotions) {
    TemporalCoherence tc;
    CameraPose pose;
    pose.position = {1, 2, 3};
    const MotionFrame first = tc.update(frameAt(pose));
    EXPECT_EQ(first.mode, MotionMode::Fresh);
    // Pure translation keeps the epoch and offsets every plane by -n.t.
    CameraPose moved = pose;
    moved.position += glm::dvec3(0.5, 0, 0);
    const Frustum fm = frameAt(moved);
    const MotionFrame t = tc.update(fm);
    EXPECT_EQ(t.mode, MotionMode::Translation);
    EXPECT_EQ(t.epoch, first.epoch);
    const Frustum f0 = frameAt(pose);
    for (int i = 0; i < kPlaneCount; ++i) EXPECT_NEAR(t.deltaD[i], fm.exactPlanes[i].w - f0.exactPlanes[i].w, 1e-6);
    // A rotation after translations starts a new epoch.
    CameraPose turned = moved;
    turned.orientation = turned.orientation * glm::angleAxis(0.01, glm::dvec3(0, 1, 0));
    const MotionFrame r0 = tc.update(frameAt(turned));
    EXPECT_NE(r0.epoch, first.epoch);
    EXPECT_EQ(r0.mode, MotionMode::Fresh);
    // Turning left (+y) again: rotation epoch, right plane trailing.
    turned.orientation = turned.orientation * glm::angleAxis(0.01, glm::dvec3(0, 1, 0));
    const MotionFrame r1 = tc.update(frameAt(turned));
    EXPECT_EQ(r1.mode, MotionMode::Rotation);
    EXPECT_EQ(r1.epoch, r0.epoch);
    EXPECT_EQ(r1.trailingPlanes, 1u << kRight);
    // Turning the other way breaks the epoch.
    turned.orientation = turned.orientation * glm::angleAxis(-0.01, glm::dvec3(0, 1, 0));
    EXPECT_NE(tc.update(frameAt(turned)).epoch, r1.epoch);
}

TEST(TemporalCoherence, TrailingPlanesPerAxis) {
    struct Case {
        glm::dvec3 axis;
        double angle;
        uint8_t trailing;
    } cases[] = {{{0, 1, 0}, -0.02, 1u << kLeft}, {{0, 1, 0}, 0.02, 1u << kRight}, {{1, 0, 0}, 0.02, 1u << kBottom},
                 {{1, 0, 0}, -0.02, 1u << kTop}, {{0, 0, 1}, 0.3, (1u << kNear) | (1u << kFar)}};
    for (const auto& c : cases) {
        TemporalCoherence tc;
        CameraPose pose;
        tc.update(frameAt(pose));
        pose.orientation = pose.orientation * glm::angleAxis(c.angle, c.axis);
        const MotionFrame m = tc.update(frameAt(pose));
        EXPECT_EQ(m.mode, MotionMode::Rotation);
        EXPECT_EQ(m.trailingPlanes, c.trailing);
    }
}

TEST(TemporalCoherence, AccumulatedRotationPastTheBoundStartsANewEpoch) {
    TemporalCoherence tc;
    CameraPose pose;
    const Frustum f = frameAt(pose);
    const double bound = M_PI - rotationBoundsOf(f).horizontalOpening;
    uint32_t epoch = tc.update(f).epoch;
    double turned = 0;
    const double step = 0.05;
    for (int i = 0; i < 200; ++i) {
        pose.orientation = pose.orientation * glm::angleAxis(step, glm::dvec3(0, 1, 0));
        turned += step;
        const MotionFrame m = tc.update(frameAt(pose));
        if (m.epoch != epoch) {
            EXPECT_GE(turned + 1e-9, bound - step);  // not earlier than needed
            EXPECT_LE(turned, bound + step);         // and never later
            return;
        }
    }
    FAIL() << "accumulated rotation never invalidated the epoch";
}

TEST(TemporalCoherence, CombinedMotionProjectionChangeAndInvalidate) {
    TemporalCoherence tc;
    CameraPose pose;
    const uint32_t e0 = tc.update(frameAt(pose)).epoch;
    pose.position.x += 1;
    pose.orientation = pose.orientation * glm::angleAxis(0.01, glm::dvec3(0, 1, 0));
    const uint32_t e1 = tc.update(frameAt(pose)).epoch;
    EXPECT_NE(e1, e0);
    const uint32_t e2 = tc.update(frameAt(pose, Projection::perspective(0.9, 1.5, 0.1, 100))).epoch;
    EXPECT_NE(e2, e1);
    EXPECT_EQ(tc.update(frameAt(pose, Projection::perspective(0.9, 1.5, 0.1, 100))).mode, MotionMode::Translation);
    tc.invalidate();
    EXPECT_NE(tc.update(frameAt(pose, Projection::perspective(0.9, 1.5, 0.1, 100))).epoch, e2);
    // A rotation about a tilted axis is not a rotation about one frustum axis.
    CameraPose tilted = pose;
    tc.update(frameAt(tilted));
    tilted.orientation = tilted.orientation * glm::angleAxis(0.01, glm::normalize(glm::dvec3(1, 1, 0)));
    EXPECT_EQ(tc.update(frameAt(tilted)).mode, MotionMode::Fresh);
}

}  // namespace
}  // namespace vfc
