#pragma once
// Bounding volumes in world space: axis-aligned box, oriented box, sphere.
// Construction from points is conservative: every input point is inside the result (up to float
// rounding, which construction pads away), so a culler can never hide a point of the geometry.

#include <glm/glm.hpp>

#include <span>

namespace vfc {

struct Aabb {
    glm::vec3 min{1.0f};  // min > max marks an empty box
    glm::vec3 max{-1.0f};

    [[nodiscard]] glm::vec3 center() const { return (min + max) * 0.5f; }
    [[nodiscard]] glm::vec3 extent() const { return (max - min) * 0.5f; }
    [[nodiscard]] bool empty() const { return !(min.x <= max.x && min.y <= max.y && min.z <= max.z); }
    void expand(const glm::vec3& p) {
        if (empty()) {
            min = max = p;
            return;
        }
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void expand(const Aabb& b) {
        if (b.empty()) return;
        if (empty()) {
            *this = b;
            return;
        }
        min = glm::min(min, b.min);
        max = glm::max(max, b.max);
    }
};

// Box with centre, three orthonormal axes (columns of `axes`) and half-lengths along them.
struct Obb {
    glm::vec3 center{0.0f};
    glm::mat3 axes{1.0f};
    glm::vec3 half{-1.0f};  // negative half marks an empty box

    [[nodiscard]] bool empty() const { return !(half.x >= 0 && half.y >= 0 && half.z >= 0); }
    // The 8 corners, in the order (±x, ±y, ±z) with bit 0 = +x, bit 1 = +y, bit 2 = +z.
    [[nodiscard]] glm::vec3 corner(int i) const;
};

struct Sphere {
    glm::vec3 center{0.0f};
    float radius = -1.0f;  // negative radius marks an empty sphere

    [[nodiscard]] bool empty() const { return !(radius >= 0); }
};

// True when every component of the volume is finite; NaN or inf volumes are never culled.
[[nodiscard]] bool isFinite(const Aabb& b);
[[nodiscard]] bool isFinite(const Obb& b);
[[nodiscard]] bool isFinite(const Sphere& s);

[[nodiscard]] Aabb aabbFromPoints(std::span<const glm::vec3> points);
// Ritter's two-pass sphere, grown until it holds every point; radius padded for rounding.
[[nodiscard]] Sphere sphereFromPoints(std::span<const glm::vec3> points);
// Principal axes of the points' covariance; falls back to world axes when degenerate.
[[nodiscard]] Obb obbFromPoints(std::span<const glm::vec3> points);
// The box with the given orthonormal axes (columns) around `points`, padded like obbFromPoints.
[[nodiscard]] Obb obbFromPointsWithAxes(std::span<const glm::vec3> points, const glm::mat3& axes);

[[nodiscard]] Obb obbFromAabb(const Aabb& b);
[[nodiscard]] Sphere sphereAround(const Aabb& b);  // circumscribed sphere of the box
[[nodiscard]] Sphere sphereAround(const Obb& b);
[[nodiscard]] Aabb aabbAround(const Obb& b);
[[nodiscard]] Aabb aabbAround(const Sphere& s);
// The largest |coordinate| of the box's corners; 0 for an empty or non-finite box (what a
// hierarchy's coordinateBound is made of).
[[nodiscard]] float largestAbsCoordinate(const Aabb& b);
// The AABB of `b` transformed by an affine matrix (Arvo's method, exact for the transformed box).
[[nodiscard]] Aabb transformAabb(const glm::mat4& m, const Aabb& b);
// The oriented box with fixed orthonormal axes around boxes added one by one: each box's reach
// along the axes comes from its centre and axes (a support function, no corners), so that a
// parent's box around K children costs 12 K dot products. Padded for rounding like the fits above.
class ObbInAxes {
public:
    explicit ObbInAxes(const glm::mat3& axes) : axes_(axes) {}
    void add(const Obb& b);  // an empty box adds nothing
    [[nodiscard]] Obb result() const;

private:
    glm::dmat3 axes_;
    glm::dvec3 lo_{1.0}, hi_{-1.0};
    bool any_ = false;
};

// The oriented box around `b` transformed by an affine matrix: axes along the images of b's axes
// (made orthonormal), extents the transformed box's exact reach along them. Exact (the image
// itself) for rigid motions and uniform scales; a containing box for any other matrix.
[[nodiscard]] Obb transformObb(const glm::mat4& m, const Obb& b);
// The sphere around `s` transformed by an affine matrix: the centre's image, the radius times a
// bound of the matrix's largest stretch (exact for rigid motions and uniform scales).
[[nodiscard]] Sphere transformSphere(const glm::mat4& m, const Sphere& s);

// Smallest-effort enclosing sphere of two spheres (exact for two).
[[nodiscard]] Sphere merge(const Sphere& a, const Sphere& b);

// Containment checks with a relative tolerance, used by tests and by hierarchy validation.
[[nodiscard]] bool contains(const Aabb& outer, const Aabb& inner, float tolerance = 0.0f);
[[nodiscard]] bool contains(const Sphere& outer, const Sphere& inner, float tolerance = 0.0f);
[[nodiscard]] bool contains(const Obb& outer, const Obb& inner, float tolerance = 0.0f);
[[nodiscard]] bool contains(const Obb& outer, const glm::vec3& p, float tolerance = 0.0f);
[[nodiscard]] bool contains(const Sphere& outer, const glm::vec3& p, float tolerance = 0.0f);

}  // namespace vfc
