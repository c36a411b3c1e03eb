#include "camera/path_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "camera/orientation.h"
#include "camera/path_io.h"
#include "camera/path_sampling.h"

namespace vfc {
namespace {

// A factory hall: long along x.
PathRequest hall(int frames = 300, uint64_t seed = 1) {
    PathRequest r;
    r.sceneMin = {-60, 0, -20};
    r.sceneMax = {60, 12, 20};
    r.frames = frames;
    r.seed = seed;
    return r;
}

constexpr NavigationKind kAllKinds[] = {NavigationKind::General, NavigationKind::Random,
                                        NavigationKind::Rotation, NavigationKind::Translation};

enum class Step { Pause, Rotation, Translation, Combined };

Step classify(const CameraPose& a, const CameraPose& b) {
    const bool moved = a.position != b.position, turned = a.orientation != b.orientation;
    return moved && turned ? Step::Combined
           : moved         ? Step::Translation
           : turned        ? Step::Rotation
                           : Step::Pause;
}

// Angle of the part of the step a^-1 b that is not about its dominant camera axis (the quantity
// cull/temporal_coherence.cpp bounds), or -1 when the step is no rotation at all.
double offAxisAngle(const glm::dquat& a, const glm::dquat& b) {
    glm::dquat q = glm::conjugate(a) * b;
    if (q.w < 0) q = -q;
    double v[3] = {std::fabs(q.x), std::fabs(q.y), std::fabs(q.z)};
    std::sort(v, v + 3);
    if (v[2] == 0) return -1;
    return 2.0 * std::hypot(v[0], v[1]);
}

bool insideBounds(const glm::dvec3& p, const PathRequest& r) {
    return glm::all(glm::greaterThanEqual(p, r.sceneMin)) &&
           glm::all(glm::lessThanEqual(p, r.sceneMax));
}

TEST(PathGenerator, KindNames) {
    for (NavigationKind k : kAllKinds) EXPECT_EQ(parseNavigationKind(navigationKindName(k)), k);
    EXPECT_EQ(parseNavigationKind("orbit"), std::nullopt);
}

TEST(PathGenerator, RequestValidation) {
    PathRequest r = hall();
    EXPECT_EQ(pathRequestError(r), std::nullopt);
    r.frames = 1;
    EXPECT_TRUE(pathRequestError(r));
    r = hall();
    r.sceneMin.x = 100;
    EXPECT_TRUE(pathRequestError(r));
    r = hall();
    r.sceneMax.y = INFINITY;
    EXPECT_TRUE(pathRequestError(r));
    r = hall();
    r.sceneMin.x = -1e308;  // finite, but the routes would overflow
    EXPECT_EQ(pathRequestError(r).value_or(""), "scene bounds reach beyond 1e15, too far for a camera path");
}

TEST(PathGenerator, EveryKindIsValidEvenlyTimedAndDeterministic) {
    for (NavigationKind k : kAllKinds) {
        SCOPED_TRACE(std::string(navigationKindName(k)));
        for (int frames : {2, 3, 300}) {
            const CameraPath a = generatePath(k, hall(frames, 7));
            ASSERT_EQ(a.keys.size(), static_cast<size_t>(frames));
            EXPECT_EQ(pathError(a), std::nullopt);
            for (size_t i = 0; i < a.keys.size(); ++i) {
                EXPECT_EQ(a.keys[i].t, i * kGeneratedFrameTime);
                EXPECT_TRUE(insideBounds(a.keys[i].pose.position, hall())) << i;
                EXPECT_NEAR(glm::length(a.keys[i].pose.orientation), 1.0, 1e-14);
            }
            EXPECT_EQ(generatePath(k, hall(frames, 7)), a);  // same seed, same bits
            // Fixed-step sampling of a generated path gives it back unchanged.
            EXPECT_EQ(samplePath(a, frames).keys.size(), a.keys.size());
            for (size_t i = 0; i < a.keys.size(); ++i)
                EXPECT_EQ(samplePath(a, frames).keys[i].pose, a.keys[i].pose);
        }
        EXPECT_NE(generatePath(k, hall(300, 7)), generatePath(k, hall(300, 8)));
    }
}

TEST(PathGenerator, GeneratedPathsSurviveTheCsvRoundTrip) {
    for (NavigationKind k : kAllKinds) {
        const CameraPath a = generatePath(k, hall(120, 3));
        CameraPath back;
        ASSERT_EQ(parseCsvPath(formatCsvPath(a), "g.csv", back), std::nullopt);
        EXPECT_EQ(back, a) << navigationKindName(k);
    }
}

TEST(PathGenerator, RotationIsAboutOneCameraAxisAndNeverMoves) {
    for (uint64_t seed : {1u, 2u, 3u, 99u}) {
        PathRequest r = hall(600, seed);
        if (seed == 3) r.start = CameraPose{{5, 1.5, 2}, orientationFromYawPitch(1.0, -0.4)};
        const CameraPath p = generatePath(NavigationKind::Rotation, r);
        int axesUsed[3] = {0, 0, 0};
        for (size_t i = 1; i < p.keys.size(); ++i) {
            const CameraPose &a = p.keys[i - 1].pose, &b = p.keys[i].pose;
            ASSERT_EQ(classify(a, b), Step::Rotation) << i;
            const double off = offAxisAngle(a.orientation, b.orientation);
            ASSERT_GE(off, 0);
            ASSERT_LT(off, 1e-9) << "step " << i;
            glm::dquat q = glm::conjugate(a.orientation) * b.orientation;
            const double v[3] = {std::fabs(q.x), std::fabs(q.y), std::fabs(q.z)};
            ++axesUsed[std::max_element(v, v + 3) - v];
        }
        if (r.start) {
            EXPECT_EQ(p.keys[0].pose.position, r.start->position);
        }
        EXPECT_GT(axesUsed[1], 0);  // turns are the common case
        EXPECT_GT(axesUsed[0], 0);  // and looking up/down happens in 20 s
    }
}

TEST(PathGenerator, TranslationNeverTurns) {
    for (uint64_t seed : {1u, 2u, 5u}) {
        PathRequest r = hall(300, seed);
        if (seed == 5) r.start = CameraPose{{-50, 6, 3}, orientationFromYawPitch(-1.3, -0.3)};
        const CameraPath p = generatePath(NavigationKind::Translation, r);
        for (size_t i = 1; i < p.keys.size(); ++i)
            ASSERT_EQ(classify(p.keys[i - 1].pose, p.keys[i].pose), Step::Translation) << i;
        if (r.start) {
            EXPECT_EQ(p.keys[0].pose, *r.start);
        }
        // Evenly sampled: constant speed.
        const double first = glm::length(p.keys[1].pose.position - p.keys[0].pose.position);
        for (size_t i = 1; i < p.keys.size(); ++i)
            EXPECT_NEAR(glm::length(p.keys[i].pose.position - p.keys[i - 1].pose.position), first,
                        0.02 * first);
    }
}

TEST(PathGenerator, GeneralTranslatesAndRotatesEveryStepEndToEnd) {
    for (int frames : {2, 300, 1000}) {
        for (bool withStart : {false, true}) {
            PathRequest r = hall(frames, 11);
            if (withStart) r.start = CameraPose{{-55, 8, -10}, orientationFromYawPitch(2.0, -0.6)};
            const CameraPath p = generatePath(NavigationKind::General, r);
            double maxTurn = 0;
            for (size_t i = 1; i < p.keys.size(); ++i) {
                const CameraPose &a = p.keys[i - 1].pose, &b = p.keys[i].pose;
                ASSERT_EQ(classify(a, b), Step::Combined) << i;
                EXPECT_GT(glm::length(b.position - a.position), 1e-3);
                EXPECT_GT(rotationAngle(a.orientation, b.orientation), 1e-6) << i;
                maxTurn = std::max(maxTurn, rotationAngle(a.orientation, b.orientation));
            }
            // Gentle: under 3 degrees a frame (5.7 while turning from a start viewpoint's heading).
            if (frames >= 300) {
                EXPECT_LT(maxTurn, withStart ? 0.1 : 0.05);
            }
            // From one end of the long (x) axis to the other.
            const double len = r.sceneMax.x - r.sceneMin.x;
            EXPECT_LT(p.keys.front().pose.position.x - r.sceneMin.x, 0.1 * len);
            EXPECT_LT(r.sceneMax.x - p.keys.back().pose.position.x, 0.1 * len);
            if (withStart) {
                EXPECT_EQ(p.keys[0].pose.position, r.start->position);
            }
            EXPECT_NEAR(p.keys.back().pose.position.y, 1.7, 1e-9);  // eye height above the floor
        }
    }
}

TEST(PathGenerator, GeneralFollowsTheLongAxisWhenItIsZ) {
    PathRequest r = hall();
    r.sceneMin = {-5, 0, -100};
    r.sceneMax = {5, 3, 30};
    const CameraPath p = generatePath(NavigationKind::General, r);
    EXPECT_LT(p.keys.front().pose.position.z, -90);
    EXPECT_GT(p.keys.back().pose.position.z, 20);
}

TEST(PathGenerator, LowWideHallKeepsItsFloorAndEyeHeight) {
    PathRequest r = hall();
    r.sceneMin = {-0.2, -0.2, -40.2};  // the built-in factory: 240 m long, 12.5 m high
    r.sceneMax = {240.2, 12.3, 40.2};
    for (NavigationKind k : kAllKinds) {
        const CameraPath p = generatePath(k, r);
        for (const Keyframe& key : p.keys) {
            EXPECT_GT(key.pose.position.y, r.sceneMin.y + 0.5) << navigationKindName(k);
            EXPECT_LT(key.pose.position.y, r.sceneMin.y + 3.0) << navigationKindName(k);
        }
    }
}

TEST(PathGenerator, RandomHasAllFourSegmentKindsAndPureSegmentsArePure) {
    for (uint64_t seed = 1; seed <= 20; ++seed) {
        const CameraPath p = generatePath(NavigationKind::Random, hall(300, seed));
        int count[4] = {0, 0, 0, 0};
        for (size_t i = 1; i < p.keys.size(); ++i) {
            const CameraPose &a = p.keys[i - 1].pose, &b = p.keys[i].pose;
            const Step s = classify(a, b);
            ++count[static_cast<int>(s)];
            if (s == Step::Rotation) {
                ASSERT_LT(offAxisAngle(a.orientation, b.orientation), 1e-9) << seed << " " << i;
            }
        }
        for (int c : count) EXPECT_GT(c, 0) << "seed " << seed;
    }
}

TEST(PathGenerator, DegenerateBoundsStillGiveValidPaths) {
    PathRequest r;
    r.sceneMin = r.sceneMax = {3, 4, 5};
    r.frames = 60;
    for (NavigationKind k : kAllKinds) {
        const CameraPath p = generatePath(k, r);
        EXPECT_EQ(pathError(p), std::nullopt) << navigationKindName(k);
        EXPECT_EQ(p.keys.size(), 60u);
    }
}

}  // namespace
}  // namespace vfc
