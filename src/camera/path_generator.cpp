// Navigation kinds by name, request validation, and dispatch to the per-kind generators.
#include "camera/path_generator.h"

#include <array>
#include <cmath>
#include <utility>

#include "camera/generator_support.h"

namespace vfc {
namespace {

constexpr std::array<std::pair<std::string_view, NavigationKind>, 4> kKinds = {{
    {"general", NavigationKind::General},
    {"random", NavigationKind::Random},
    {"rotation", NavigationKind::Rotation},
    {"translation", NavigationKind::Translation},
}};

bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

std::optional<NavigationKind> parseNavigationKind(std::string_view name) {
    for (const auto& [n, k] : kKinds)
        if (n == name) return k;
    return std::nullopt;
}

std::string_view navigationKindName(NavigationKind kind) {
    for (const auto& [n, k] : kKinds)
        if (k == kind) return n;
    return "?";
}

std::optional<std::string> pathRequestError(const PathRequest& r) {
    if (!finite(r.sceneMin) || !finite(r.sceneMax)) return "scene bounds are not finite";
    // The routes scale with the box (its diagonal, steps along it): far beyond any scene, they
    // would overflow to infinity.
    constexpr double kLargest = 1e15;
    for (int a = 0; a < 3; ++a)
        if (std::fabs(r.sceneMin[a]) > kLargest || std::fabs(r.sceneMax[a]) > kLargest)
            return "scene bounds reach beyond 1e15, too far for a camera path";
    if (!(r.sceneMin.x <= r.sceneMax.x && r.sceneMin.y <= r.sceneMax.y &&
          r.sceneMin.z <= r.sceneMax.z))
        return "scene bounds are empty (min > max)";
    if (r.frames < 2) return "a path needs at least 2 frames";
    if (r.start) {
        if (auto e = poseError(*r.start)) return "start viewpoint: " + *e;
    }
    return std::nullopt;
}

CameraPath generatePath(NavigationKind kind, const PathRequest& r) {
    switch (kind) {
        case NavigationKind::General:
            return gen::generateGeneral(r);
        case NavigationKind::Random:
            return gen::generateRandom(r);
        case NavigationKind::Rotation:
            return gen::generateRotation(r);
        case NavigationKind::Translation:
            return gen::generateTranslation(r);
    }
    return {};
}

}  // namespace vfc
