#pragma once
// The conservative screen footprint of a world-space box: the pixel rectangle that contains every
// pixel any geometry inside the box can cover, and the nearest window depth any of it can have.
// A box that reaches the near plane or behind the eye has no such bound (its projection is
// unbounded) and is never judged occluded; one that lies wholly off the image, or wholly on the
// clipped side of the near or the far plane, covers no pixel at all. GL-free; docs/occlusion.md says why the margins are as
// they are.

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include <array>

#include "vfc/math/bounds.h"

namespace vfc {

// The sample spread: how far (window pixels, any direction) the centre of a pixel that geometry
// inside a box rasterizes may lie from the box's exact projection. The GPU snaps vertices to its
// sub-pixel grid, 2^-bits of a pixel (GL_SUBPIXEL_BITS: at least 4 by the GL's rules, 8 on
// llvmpipe and common GPUs), after a float transform whose error the box's growth
// (grownForRounding) already covers; snapping moves a vertex by at most 2^-bits each way, under
// 1.5 * 2^-bits across. The spread is twice the grid step: 2^(1 - bits), with bits taken between 4
// and 8, so 1/8 pixel at worst and 1/128 at best. docs/occlusion.md.
[[nodiscard]] double sampleSpreadFor(int subpixelBits);
inline constexpr double kWorstSampleSpread = 0.125;  // 4 sub-pixel bits, the least the GL allows

struct ScreenBox {
    bool bounded = false;   // the rectangle and depth below hold (in front of the near plane, on the image)
    bool noPixels = false;  // wholly off the image or clipped away: nothing inside can cover a pixel
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // inclusive pixel rectangle, window coordinates, clamped
    // Window depth in [0, 1] (glDepthRange 0..1), a lower bound of every fragment of the box's
    // geometry: the nearest corner's depth less depthRounding.
    float nearDepth = 0.0f;
    double depthRounding = 0.0;  // clipDepthRounding of the box: what any depth bound of it must allow
    // When bounded: the projected corners in window pixels (x right, y up), whose convex hull holds
    // the box's silhouette.
    std::array<glm::dvec2, 8> corners{};
    double sampleSpread = kWorstSampleSpread;  // the spread the rectangle was made with
};

// `box` grown for the GPU's single-precision transforms: by 10^-4 of its size and 10^-5 of its
// largest coordinate (the float error of a transformed vertex grows with the coordinates, and near
// the eye it is larger than a pixel or the depth margin), so geometry inside `box` lies strictly
// inside the grown box wherever the GPU rasterizes it.
[[nodiscard]] Aabb grownForRounding(const Aabb& box);

// How far (window depth) the GPU's window depth of a point of `grown` (a box in front of the eye,
// already grown) may lie from its exact value, from the vertex shader's single-precision clip
// transform: clip z and w are each rounded to within a few float ulps of the magnitudes summed,
// |row . world| with the coordinates' absolute values, and z / w inherits both errors over w. No
// growth of the box covers this: moving a point changes z and w together, while their rounding
// errors are independent. It is what makes depth far from the world's origin coarse (a model 6 km
// out shows surfaces 20 cm apart z-fighting at 100 m), so a bound that left it out would hide a
// leaf that shows there. Infinite when a corner lies on or behind the eye's plane (w <= 0).
// docs/occlusion.md, "Why it is exact".
[[nodiscard]] double clipDepthRounding(const Aabb& grown, const glm::dmat4& viewProjection);

// `viewProjection` maps world to clip space exactly as the vertex shader does; the viewport is
// width x height pixels at the origin. The box is grown (grownForRounding) before it is
// projected; the rectangle holds the pixels whose centres lie within `sampleSpread` of the
// projection (none: noPixels).
[[nodiscard]] ScreenBox projectBox(const Aabb& box, const glm::dmat4& viewProjection, int width, int height,
                                   double sampleSpread = kWorstSampleSpread);
// The same for a box that is already grown.
[[nodiscard]] ScreenBox projectGrownBox(const Aabb& grown, const glm::dmat4& viewProjection, int width, int height,
                                        double sampleSpread = kWorstSampleSpread);

// Whether the pixels [x0, x1] x [y0, y1] (inclusive) may hold a pixel the box covers: false only
// when one edge of the convex hull of its projected corners, moved out by the sample spread, separates
// the square's pixel centres from the hull. `s` must be bounded.
class SilhouetteTest {
public:
    explicit SilhouetteTest(const ScreenBox& s);
    [[nodiscard]] bool touches(int x0, int y0, int x1, int y1) const;

private:
    struct Edge {
        glm::dvec2 normal;  // outward, unit
        double offset;      // the hull lies where dot(normal, p) <= offset (margin included)
    };
    std::array<Edge, 8> edges_{};
    int edgeCount_ = 0;
};

}  // namespace vfc
