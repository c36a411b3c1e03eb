#include "scene/gltf/camera_import.h"

#include <tiny_gltf.h>

#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace vfc {
namespace {

// A camera without zfar has an infinite projection; the culler needs a finite far plane, so the
// far plane goes this many near distances away.
constexpr double kInfiniteFarRatio = 1e5;

}  // namespace

std::optional<std::string> unusableCamera(const tinygltf::Camera& c, int index) {
    const std::string name = "camera " + std::to_string(index);
    if (c.type == "orthographic") return name + " is orthographic; only perspective cameras become viewpoints";
    if (c.type != "perspective") return name + " has unknown type '" + c.type + "'; skipped";
    const auto& p = c.perspective;
    if (!(std::isfinite(p.yfov) && p.yfov > 0 && p.yfov < M_PI)) return name + ": yfov is out of range; skipped";
    if (!(std::isfinite(p.znear) && p.znear > 0)) return name + ": znear must be > 0; skipped";
    if (p.zfar != 0 && !(std::isfinite(p.zfar) && p.zfar > p.znear))
        return name + ": zfar must be greater than znear; skipped";
    return std::nullopt;
}

std::optional<Viewpoint> cameraViewpoint(const tinygltf::Camera& c, int index, const glm::dmat4& world) {
    // Gram-Schmidt on the view direction (-Z) and up (+Y) axes keeps where the camera looks.
    const glm::dvec3 zAxis(world[2]), yAxis(world[1]);
    if (!(glm::length(zAxis) > 0)) return std::nullopt;
    const glm::dvec3 z = glm::normalize(zAxis);
    const glm::dvec3 yOrtho = yAxis - glm::dot(yAxis, z) * z;
    if (!(glm::length(yOrtho) > 1e-12)) return std::nullopt;
    const glm::dvec3 y = glm::normalize(yOrtho);
    const glm::dvec3 x = glm::cross(y, z);
    Viewpoint v;
    v.name = c.name.empty() ? "camera " + std::to_string(index) : c.name;
    v.pose.position = glm::dvec3(world[3]);
    v.pose.orientation = glm::normalize(glm::quat_cast(glm::dmat3(x, y, z)));
    v.fovY = c.perspective.yfov;
    v.nearDist = c.perspective.znear;
    v.farDist = c.perspective.zfar > 0 ? c.perspective.zfar : c.perspective.znear * kInfiniteFarRatio;
    return v;
}

}  // namespace vfc
