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

struct ScreenBox {
    bool bounded = false;   // the rectangle and depth below hold (in front of the near plane, on the image)
    bool noPixels = false;  // wholly off the image or clipped away: nothing inside can cover a pixel
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // inclusive pixel rectangle, window coordinates, clamped
    float nearDepth = 0.0f;              // window depth in [0, 1] (glDepthRange 0..1), a lower bound
    // When bounded: the projected corners in window pixels (x right, y up), whose convex hull holds
    // the box's silhouette.
    std::array<glm::dvec2, 8> corners{};
};

// `box` grown for the GPU's single-precision transforms: by 10^-4 of its size and 10^-5 of its
// largest coordinate (the float error of a transformed vertex grows with the coordinates, and near
// the eye it is larger than a pixel or the depth margin), so geometry inside `box` lies strictly
// inside the grown box wherever the GPU rasterizes it.
[[nodiscard]] Aabb grownForRounding(const Aabb& box);

// `viewProjection` maps world to clip space exactly as the vertex shader does; the viewport is
// width x height pixels at the origin. The box is grown (grownForRounding) before it is
// projected, and the rectangle by one pixel on every side.
[[nodiscard]] ScreenBox projectBox(const Aabb& box, const glm::dmat4& viewProjection, int width, int height);
// The same for a box that is already grown: a piece of a grown box (the pieces together cover
// it, so whatever the GPU rasterizes of the original box's geometry lies in one of them).
[[nodiscard]] ScreenBox projectGrownBox(const Aabb& grown, const glm::dmat4& viewProjection, int width, int height);

// Whether the pixels [x0, x1] x [y0, y1] (inclusive) may hold a pixel the box covers: false only
// when one edge of the convex hull of its projected corners, moved out by one pixel (the
// rectangle's margin), separates the square from the hull. `s` must be bounded.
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
