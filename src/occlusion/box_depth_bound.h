#pragma once
// A lower bound of the window depth that geometry inside a box can have over a rectangle of
// pixels, tighter than the box's nearest corner: the depth of each face of the box that faces the
// eye, which is an affine function of the window position (depth interpolates linearly across any
// plane). A ray from the eye enters a box through the last of its front faces' planes it crosses,
// so at every pixel the box covers, its depth is at least each front plane's depth there, and the
// minimum of an affine function over a rectangle lies at a corner. A box seen obliquely (a facade
// down a street) thus gets a bound that recedes with it instead of its near end's everywhere.
// GL-free; docs/occlusion.md ("Why it is exact") says why it is conservative.

#include <array>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "vfc/math/bounds.h"

namespace vfc {

// What the bound needs of the view, computed once per frame.
struct DepthBoundView {
    glm::dmat4 viewProjection{1.0};         // world -> clip, the matrix the GPU receives
    glm::dmat4 inverseViewProjection{1.0};  // clip -> world
    glm::dvec3 eye{0.0};                    // the centre of projection, world space
    int width = 0, height = 0;              // the viewport, pixels

    [[nodiscard]] static DepthBoundView of(const glm::dmat4& viewProjection, int width, int height);
};

class BoxDepthBound {
public:
    // `grown` is a box already grown for the GPU's rounding (screen_box.h), wholly in front of the
    // near plane; `sampleSpread` is how far (pixels) a fragment's sample may lie from the box's
    // exact projection.
    BoxDepthBound(const Aabb& grown, const DepthBoundView& view, double sampleSpread);

    // A lower bound, in window depth, of every fragment the box's geometry can produce at the
    // pixels [x0, x1] x [y0, y1] (inclusive), or 0 where the box has no usable front face; never
    // more than the depth of the box's farthest corner, which no point of the box lies beyond.
    [[nodiscard]] double lowerBound(int x0, int y0, int x1, int y1) const;

private:
    struct Plane {
        double a = 0, b = 0, c = 0;  // window depth = a x + b y + c at window position (x, y)
    };
    std::array<Plane, 3> planes_{};
    int planeCount_ = 0;
    double spread_ = 0.0;
    double farthest_ = 1.0;  // window depth of the box's farthest corner
};

}  // namespace vfc
