#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "camera/camera_rig.h"
#include "camera/orientation.h"
#include "camera/path_recorder.h"
#include "vfc/math/frustum.h"

namespace vfc {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

FlyController flyAt(const glm::dvec3& p, double yaw, double pitch) {
    FlyController c;
    c.setPose(CameraPose{p, orientationFromYawPitch(yaw, pitch)});
    c.setSpeed(2.0);
    return c;
}

void expectVecNear(const glm::dvec3& a, const glm::dvec3& b, double eps = 1e-9) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

TEST(FlyController, WasdMovesAlongTheViewDirection) {
    FlyController c = flyAt({1, 2, 3}, 0.7, 0.3);
    const CameraPose before = c.pose();
    InputState in;
    in.dt = 0.5;
    in.forward = true;
    c.update(in);
    expectVecNear(c.pose().position,
                  before.position + before.forward() * 1.0);  // 2 units/s * 0.5 s
    in.forward = false;
    in.right = true;
    const glm::dvec3 p = c.pose().position;
    c.update(in);
    expectVecNear(c.pose().position, p + before.right() * 1.0);
    in.right = false;
    in.up = true;
    const glm::dvec3 q = c.pose().position;
    c.update(in);
    expectVecNear(c.pose().position, q + glm::dvec3(0, 1, 0));  // E: world up, not camera up
    EXPECT_EQ(c.pose().orientation, before.orientation);        // moving never turns
}

TEST(FlyController, SpeedModifiersAndWheel) {
    const auto moved = [](bool shift, bool alt) {
        FlyController c = flyAt({0, 0, 0}, 0, 0);
        InputState in;
        in.dt = 1.0;
        in.back = true;
        in.shift = shift;
        in.alt = alt;
        c.update(in);
        return glm::length(c.pose().position);
    };
    EXPECT_NEAR(moved(false, false), 2.0, 1e-12);
    EXPECT_NEAR(moved(true, false), 8.0, 1e-12);
    EXPECT_NEAR(moved(false, true), 0.5, 1e-12);
    FlyController c = flyAt({0, 0, 0}, 0, 0);
    InputState in;
    in.wheel = 2;
    c.update(in);
    EXPECT_NEAR(c.speed(), 2.0 * FlyController::kWheelFactor * FlyController::kWheelFactor, 1e-12);
    EXPECT_EQ(c.pose().position, glm::dvec3(0));  // no dt, no movement
}

TEST(FlyController, DiagonalIsNotFaster) {
    FlyController c = flyAt({0, 0, 0}, 0, 0);
    InputState in;
    in.dt = 1.0;
    in.forward = in.left = true;
    c.update(in);
    EXPECT_NEAR(glm::length(c.pose().position), 2.0, 1e-12);
}

TEST(FlyController, LookNeedsRightButtonAndPitchIsClamped) {
    FlyController c = flyAt({0, 0, 0}, 0, 0);
    InputState in;
    in.mouseDelta = {100, 0};
    c.update(in);
    EXPECT_EQ(c.pose().orientation, orientationFromYawPitch(0, 0));  // no button, no look
    in.rightButton = true;
    c.update(in);
    EXPECT_LT(c.pose().forward().x, 0.0 + 1.0);  // turned
    EXPECT_GT(c.pose().forward().x, 0.0);        // mouse right turns right (+x from -z)
    in.mouseDelta = {0, -1e6};                   // far past straight up
    c.update(in);
    const CameraPose p = c.pose();
    EXPECT_NEAR(std::asin(p.forward().y), kMaxPitch, 1e-9);
    EXPECT_GT(p.up().y, 0.0);              // never flipped over
    EXPECT_NEAR(p.right().y, 0.0, 1e-12);  // no roll
    EXPECT_NEAR(glm::length(p.orientation), 1.0, 1e-15);
    in.mouseDelta = {0, 2e6};
    c.update(in);
    EXPECT_NEAR(std::asin(c.pose().forward().y), -kMaxPitch, 1e-9);
}

TEST(OrbitController, RotatePanDolly) {
    OrbitController c;
    c.setPose(CameraPose{{0, 0, 10}, orientationFromYawPitch(0, 0)}, 10);
    expectVecNear(c.target(), {0, 0, 0});
    InputState in;
    in.leftButton = true;
    in.mouseDelta = {std::numbers::pi / 2 / c.rotateSensitivity, 0};
    c.update(in);
    expectVecNear(c.pose().position,
                  {-10, 0, 0});  // dragging right turns the model right: the camera goes left
    expectVecNear(c.target(), {0, 0, 0});
    in.mouseDelta = {0, -1e6};
    c.update(in);
    EXPECT_NEAR(std::asin(c.pose().forward().y), kMaxPitch,
                1e-9);  // dragged up: looking up from below, clamped
    InputState pan;
    pan.middleButton = true;
    pan.mouseDelta = {10, 0};
    const CameraPose before = c.pose();
    c.update(pan);
    expectVecNear(c.target(), -before.right() * (10 * c.panSensitivity * 10));
    pan.middleButton = false;
    pan.leftButton = pan.shift = true;  // shift + left pans too
    c.update(pan);
    expectVecNear(c.target(), -before.right() * (20 * c.panSensitivity * 10));
    EXPECT_EQ(c.pose().orientation, before.orientation);
    InputState wheel;
    wheel.wheel = 1;
    c.update(wheel);
    EXPECT_NEAR(c.distance(), 10 * OrbitController::kDollyFactor, 1e-12);
}

TEST(FrameBounds, WholeBoxIsInsideTheFrustum) {
    const glm::dvec3 lo(-30, -1, 5), hi(90, 14, 22);
    for (double aspect : {0.5, 1.0, 16.0 / 9.0}) {
        for (double yaw : {0.0, 0.8, 2.5}) {
            for (double pitch : {-1.2, 0.0, 0.6}) {
                const double fovY = 50 * kDeg;
                const FramedView v =
                    frameBounds(lo, hi, orientationFromYawPitch(yaw, pitch), fovY, aspect);
                Frustum f;
                ASSERT_EQ(makeFrustum(v.pose,
                                      Projection::perspective(fovY, aspect, v.nearDist, v.farDist),
                                      200.0f, f),
                          std::nullopt);
                for (int c = 0; c < 8; ++c) {
                    const glm::dvec3 corner((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y,
                                            (c & 4) ? hi.z : lo.z);
                    for (int k = 0; k < kPlaneCount; ++k) {
                        const glm::dvec4& pl = f.exactPlanes[k];
                        EXPECT_LT(glm::dot(glm::dvec3(pl), corner) + pl.w, 0.0)
                            << "corner " << c << " plane " << k << " aspect " << aspect << " yaw "
                            << yaw;
                    }
                }
                EXPECT_NEAR(rotationAngle(v.pose.orientation, orientationFromYawPitch(yaw, pitch)),
                            0.0, 1e-12);
            }
        }
    }
}

TEST(CameraRig, TabKeepsThePoseFrameAndHome) {
    CameraRig rig;
    const CameraPose home{{1, 2, 3}, orientationFromYawPitch(0.4, -0.2)};
    rig.setHome(home);
    rig.reset();
    EXPECT_EQ(rig.pose().position, home.position);
    rig.toggleMode();
    EXPECT_EQ(rig.mode(), NavigationMode::Orbit);
    expectVecNear(rig.pose().position, home.position);
    const FramedView v = rig.frame({-1, -1, -1}, {1, 1, 1}, 1.0, 1.0);
    expectVecNear(rig.orbit().target(), {0, 0, 0});
    expectVecNear(rig.pose().position, v.pose.position);
    rig.toggleMode();
    expectVecNear(rig.pose().position, v.pose.position);
    rig.reset();
    expectVecNear(rig.pose().position, home.position);
    EXPECT_NEAR(rotationAngle(rig.pose().orientation, home.orientation), 0.0, 1e-9);
}

TEST(PathRecorder, RecordsRelativeTimesAndSkipsRepeats) {
    PathRecorder rec;
    rec.start();
    rec.record(10.0, CameraPose{{0, 0, 0}});
    rec.record(10.0, CameraPose{{9, 9, 9}});  // same timestamp: skipped
    rec.record(10.5, CameraPose{{1, 0, 0}});
    ASSERT_EQ(rec.path().keys.size(), 2u);
    EXPECT_EQ(rec.path().keys[0].t, 0.0);
    EXPECT_EQ(rec.path().keys[1].t, 0.5);
    EXPECT_EQ(pathError(rec.path()), std::nullopt);
}

TEST(PathPlayer, PlaysPausesAndLoops) {
    CameraPath path;
    path.keys.push_back({0.0, CameraPose{{0, 0, 0}}, {}});
    path.keys.push_back({2.0, CameraPose{{2, 0, 0}}, {}});
    PathPlayer once(path, false);
    once.update(0.5);
    EXPECT_NEAR(once.current().pose.position.x, 0.5, 1e-12);
    once.paused = true;
    once.update(1.0);
    EXPECT_NEAR(once.current().pose.position.x, 0.5, 1e-12);
    once.paused = false;
    once.update(2.0);
    EXPECT_TRUE(once.finished());
    EXPECT_EQ(once.current().pose.position.x, 2.0);
    PathPlayer looping(path, true);
    looping.update(2.5);
    EXPECT_FALSE(looping.finished());
    EXPECT_NEAR(looping.current().pose.position.x, 0.5, 1e-12);
}

// --step-path: one keyframe per frame, each exactly as the path has it (roll included), so the
// viewer culls the poses a headless capture of the path culls.
TEST(PathPlayer, KeyframePerFrameShowsEveryKeyframeExactly) {
    CameraPath path;
    for (int i = 0; i < 3; ++i) {
        const glm::dquat q = glm::angleAxis(0.3 * i + 0.1, glm::normalize(glm::dvec3(1, 2, 3)));  // rolls
        path.keys.push_back({0.7 * i, CameraPose{{i * 1.1, 0.2, -i / 3.0}, q}, {}});
    }
    PathPlayer once(path, false, PlayClock::KeyframePerFrame);
    for (size_t i = 0; i < path.keys.size(); ++i) {
        once.update(123.0);  // the clock's dt is ignored
        EXPECT_EQ(once.current().pose.position, path.keys[i].pose.position) << i;
        EXPECT_EQ(once.current().pose.orientation, path.keys[i].pose.orientation) << i;
        EXPECT_EQ(once.time(), path.keys[i].t) << i;
        EXPECT_EQ(once.finished(), i + 1 == path.keys.size()) << i;
    }
    PathPlayer looping(path, true, PlayClock::KeyframePerFrame);
    looping.paused = true;
    looping.update(0.0);  // a paused player still shows the first keyframe
    looping.update(0.0);
    EXPECT_EQ(looping.current().pose.position, path.keys[0].pose.position);
    looping.paused = false;
    for (int i = 0; i < 4; ++i) looping.update(0.0);
    EXPECT_FALSE(looping.finished());
    EXPECT_EQ(looping.current().pose.position, path.keys[1].pose.position);  // 4 steps on from key 0, wrapped
}

}  // namespace
}  // namespace vfc
