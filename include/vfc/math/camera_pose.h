#pragma once
// Camera pose and projection: the exact (double) description of a view that every culler and the
// renderer derive their own data from.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <optional>
#include <string>

namespace vfc {

// Camera-to-world pose in the glTF camera convention: the camera looks down its local -Z with +Y
// up. Double precision so that motion classification and reference tests are exact enough.
struct CameraPose {
    glm::dvec3 position{0.0};
    glm::dquat orientation{1.0, 0.0, 0.0, 0.0};  // (w, x, y, z)

    [[nodiscard]] glm::dvec3 right() const { return orientation * glm::dvec3(1, 0, 0); }
    [[nodiscard]] glm::dvec3 up() const { return orientation * glm::dvec3(0, 1, 0); }
    [[nodiscard]] glm::dvec3 forward() const { return orientation * glm::dvec3(0, 0, -1); }
    [[nodiscard]] glm::dmat4 viewMatrix() const;  // world -> view
    friend bool operator==(const CameraPose&, const CameraPose&) = default;
};

// Off-axis perspective (glFrustum): extents of the near rectangle in view space, and the depths
// of the near and far planes. Symmetric when left == -right and bottom == -top.
struct Projection {
    double left = -0.1, right = 0.1, bottom = -0.1, top = 0.1;
    double nearDist = 0.1, farDist = 1000.0;

    [[nodiscard]] static Projection perspective(double fovYRadians, double aspect, double nearDist, double farDist);
    [[nodiscard]] bool symmetric() const { return left == -right && bottom == -top; }
    [[nodiscard]] double fovY() const;  // full vertical angle (radians)
    [[nodiscard]] double aspect() const { return (right - left) / (top - bottom); }
    [[nodiscard]] glm::dmat4 matrix() const;  // OpenGL clip-space projection
    friend bool operator==(const Projection&, const Projection&) = default;
};

// Reason a projection cannot form a frustum (near <= 0, far <= near, zero or inverted extents,
// non-finite values), or nothing when it is valid.
[[nodiscard]] std::optional<std::string> projectionError(const Projection& p);
[[nodiscard]] std::optional<std::string> poseError(const CameraPose& p);

}  // namespace vfc
