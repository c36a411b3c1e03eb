#include "app/bench/scaling_bench.h"

#include "camera/path_generator.h"
#include "vfc/cull/registry.h"
#include "vfc/math/frustum.h"

#include <chrono>

namespace vfc {

std::vector<std::string> defaultScalingSpecs() {
    std::vector<std::string> specs;
    for (const CullerInfo& c : cullerRegistry()) specs.push_back(std::string(c.name) + (c.paperFamily ? ":pc,oct,mask,tr" : ""));
    return specs;
}

Projection scalingProjection() {
    return Projection::perspective(glm::radians(60.0), 16.0 / 9.0, 0.1, kScalingFarDistance);
}

std::optional<std::string> measureScalingPoint(ScalingFamily family, uint64_t leaves, uint64_t seed, int frames,
                                               int repeats, const std::vector<std::string>& specs, ScalingPoint& out) {
    out = ScalingPoint{};
    out.family = family;
    out.requestedLeaves = leaves;
    Scene scene;
    const int64_t heapBefore = heapBytesInUse();
    const auto t0 = std::chrono::steady_clock::now();
    makeScalingScene(family, leaves, seed, scene);
    out.sceneMillis = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    out.sceneBytes = heapBytesInUse() - heapBefore;
    const CullHierarchy& h = scene.authored.bvh;

    // The same walk for every family and size: only the scene around it changes.
    PathRequest walk;
    walk.sceneMin = glm::dvec3(-kScalingWalkHalfLength, 0.0, -0.1 * kScalingWalkHalfLength);
    walk.sceneMax = glm::dvec3(kScalingWalkHalfLength, 60.0, 0.1 * kScalingWalkHalfLength);
    walk.frames = frames;
    walk.seed = seed;
    if (auto e = pathRequestError(walk)) return "--scaling walk: " + *e;
    const CameraPath path = generatePath(NavigationKind::General, walk);
    const Projection projection = scalingProjection();
    std::vector<Frustum> frusta;
    for (const Keyframe& k : path.keys) {
        Frustum f;
        if (auto e = makeFrustum(k.pose, projection, h.coordinateBound, f)) return "--scaling walk: " + *e;
        frusta.push_back(f);
    }
    out.cell = measureCell(h, frusta, specs, repeats, nullptr);
    out.cell.scene = std::string(scalingFamilyName(family));
    out.cell.path = "general walk";
    return std::nullopt;
}

}  // namespace vfc
