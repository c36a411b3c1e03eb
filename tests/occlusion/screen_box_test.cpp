// The screen box of a world-space box contains every pixel any point inside it projects to, and
// its depth is a lower bound of their depths, and its silhouette test accepts every pixel of theirs;
// boxes that reach the near plane are unbounded.
#include "occlusion/screen_box.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "vfc/math/camera_pose.h"

namespace vfc {
namespace {

constexpr int kWidth = 320, kHeight = 180;

glm::dmat4 viewProjection(const CameraPose& pose) {
    const Projection p = Projection::perspective(1.0, double(kWidth) / kHeight, 0.5, 200.0);
    return glm::dmat4(glm::mat4(p.matrix() * pose.viewMatrix()));
}

TEST(ScreenBox, ContainsTheProjectionOfEveryPointInsideTheBox) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> c(-20.0f, 20.0f), e(0.01f, 6.0f), u(0.0f, 1.0f);
    CameraPose pose;
    pose.position = {0.0, 1.0, 30.0};
    const glm::dmat4 vp = viewProjection(pose);
    int bounded = 0, centred = 0;
    for (int i = 0; i < 3000; ++i) {
        Aabb box;
        const glm::vec3 centre{c(rng), c(rng), c(rng)}, extent{e(rng), e(rng), e(rng)};
        box.min = centre - extent;
        box.max = centre + extent;
        const ScreenBox s = projectBox(box, vp, kWidth, kHeight);
        if (!s.bounded) continue;
        ++bounded;
        const SilhouetteTest silhouette(s);
        for (int k = 0; k < 400; ++k) {
            const glm::dvec3 p =
                glm::dvec3(box.min) + glm::dvec3(u(rng), u(rng), u(rng)) * glm::dvec3(box.max - box.min);
            const glm::dvec4 clip = vp * glm::dvec4(p, 1.0);
            ASSERT_GT(clip.w, 0.0);
            const double x = (clip.x / clip.w + 1.0) * 0.5 * kWidth, y = (clip.y / clip.w + 1.0) * 0.5 * kHeight;
            const double depth = clip.z / clip.w * 0.5 + 0.5;
            ASSERT_LE(s.nearDepth, depth);
            // Points off the image are not its business. A pixel is rasterized where its centre is
            // covered: one whose centre lies within kWorstSampleSpread of a point inside the box is in
            // the rectangle and the silhouette.
            if (x < 0 || y < 0 || x >= kWidth || y >= kHeight) continue;
            const int px = int(std::floor(x)), py = int(std::floor(y));
            if (std::hypot(px + 0.5 - x, py + 0.5 - y) > kWorstSampleSpread) continue;
            ++centred;
            ASSERT_TRUE(silhouette.touches(px, py, px, py))
                << "pixel " << x << "," << y << " of a point inside the box is outside its silhouette";
            ASSERT_GE(px, s.x0);
            ASSERT_LE(px, s.x1);
            ASSERT_GE(py, s.y0);
            ASSERT_LE(py, s.y1);
        }
    }
    EXPECT_GT(bounded, 500);  // most of the boxes are in front of the camera and on the image
    EXPECT_GT(centred, 8000);
}

TEST(ScreenBox, TheSilhouetteOfAnObliqueBoxLeavesOutMostOfItsRectangle) {
    // A long thin box seen diagonally: its silhouette is a slanted band, its rectangle the band's
    // bounding box; the rectangle's far corners are not touched, its centre is.
    CameraPose pose;
    pose.position = {0.0, 0.0, 30.0};
    const glm::dmat4 vp = viewProjection(pose);
    const Aabb rod{{-10.0f, -0.2f, -0.2f}, {10.0f, 0.2f, 0.2f}};
    glm::dmat4 tilt = vp * glm::rotate(glm::dmat4(1.0), 0.6, glm::dvec3(0, 0, 1));
    const ScreenBox s = projectBox(rod, tilt, kWidth, kHeight);
    ASSERT_TRUE(s.bounded);
    const SilhouetteTest silhouette(s);
    const int cx = (s.x0 + s.x1) / 2, cy = (s.y0 + s.y1) / 2;
    EXPECT_TRUE(silhouette.touches(cx, cy, cx, cy));
    EXPECT_TRUE(silhouette.touches(s.x0, s.y0, s.x1, s.y1));  // the whole rectangle holds the band
    // Rotated counter-clockwise, the band runs from lower left to upper right.
    EXPECT_FALSE(silhouette.touches(s.x0, s.y1 - 2, s.x0 + 2, s.y1));
    EXPECT_FALSE(silhouette.touches(s.x1 - 2, s.y0, s.x1, s.y0 + 2));
}

TEST(ScreenBox, ABoxThroughTheNearPlaneIsUnboundedAndOneBehindItOrOffTheImageCoversNoPixel) {
    CameraPose pose;  // at the origin, looking down -z; near plane at z = -0.5, far at -200
    const glm::dmat4 vp = viewProjection(pose);
    Aabb around{{-1, -1, -1}, {1, 1, 1}};  // the eye inside the box
    EXPECT_FALSE(projectBox(around, vp, kWidth, kHeight).bounded);
    EXPECT_FALSE(projectBox(around, vp, kWidth, kHeight).noPixels);
    Aabb crossing{{-1, -1, -3}, {1, 1, -0.3f}};  // straddles the near plane
    EXPECT_FALSE(projectBox(crossing, vp, kWidth, kHeight).bounded);
    EXPECT_FALSE(projectBox(crossing, vp, kWidth, kHeight).noPixels);
    for (const Aabb& gone : {Aabb{{-1, -1, 2}, {1, 1, 4}},          // behind the eye
                             Aabb{{-1, -1, -0.4f}, {1, 1, -0.1f}},  // between the eye and the near plane
                             Aabb{{-1, -1, -260}, {1, 1, -210}},    // beyond the far plane
                             Aabb{{40, -1, -12}, {44, 1, -10}}}) {  // beside the image
        EXPECT_FALSE(projectBox(gone, vp, kWidth, kHeight).bounded);
        EXPECT_TRUE(projectBox(gone, vp, kWidth, kHeight).noPixels);
    }
    Aabb ahead{{-1, -1, -12}, {1, 1, -10}};
    const ScreenBox s = projectBox(ahead, vp, kWidth, kHeight);
    ASSERT_TRUE(s.bounded);
    EXPECT_LT(s.x0, kWidth / 2);
    EXPECT_GT(s.x1, kWidth / 2);
    EXPECT_GT(s.nearDepth, 0.0f);
    EXPECT_LT(s.nearDepth, 1.0f);
    EXPECT_FALSE(projectBox(Aabb{}, vp, kWidth, kHeight).bounded);  // empty
}

TEST(ScreenBox, TheSampleSpreadIsTwiceTheSubpixelGrid) {
    EXPECT_EQ(sampleSpreadFor(4), 0.125);
    EXPECT_EQ(sampleSpreadFor(8), 1.0 / 128);
    EXPECT_EQ(sampleSpreadFor(0), 0.125);     // a context claiming fewer than the GL's least: the least
    EXPECT_EQ(sampleSpreadFor(12), 1.0 / 128);  // finer grids are not trusted further
}

TEST(ScreenBox, ABoxBetweenPixelCentresCoversNoPixelAndOneOverACentreCoversThatPixel) {
    // The camera at the origin looking down -z; boxes 10 units away whose projection spans
    // window columns [a, b] and rows [50.4, 50.6] (holding the centre of row 50).
    const glm::dmat4 vp = viewProjection(CameraPose{});
    auto boxOverColumns = [&](double a, double b) {
        auto worldX = [&](double windowX) { return (2.0 * windowX / kWidth - 1.0) * 10.0 / vp[0][0]; };
        auto worldY = [&](double windowY) { return (2.0 * windowY / kHeight - 1.0) * 10.0 / vp[1][1]; };
        return Aabb{{float(worldX(a)), float(worldY(50.4)), -10.0f}, {float(worldX(b)), float(worldY(50.6)), -10.0f}};
    };
    // Centres at 100.5 and 101.5, each 0.2 away: further than kWorstSampleSpread.
    const ScreenBox between = projectBox(boxOverColumns(100.7, 101.3), vp, kWidth, kHeight);
    EXPECT_TRUE(between.noPixels);
    EXPECT_FALSE(between.bounded);
    const ScreenBox over = projectBox(boxOverColumns(101.4, 101.6), vp, kWidth, kHeight);
    ASSERT_TRUE(over.bounded);
    EXPECT_EQ(over.x0, 101);
    EXPECT_EQ(over.x1, 101);
    EXPECT_EQ(over.y0, 50);
    EXPECT_EQ(over.y1, 50);
    // Within kWorstSampleSpread of a centre counts as covering it.
    const ScreenBox near = projectBox(boxOverColumns(100.6, 101.3), vp, kWidth, kHeight);
    ASSERT_TRUE(near.bounded);
    EXPECT_EQ(near.x0, 100);
    EXPECT_EQ(near.x1, 100);
}

}  // namespace
}  // namespace vfc
