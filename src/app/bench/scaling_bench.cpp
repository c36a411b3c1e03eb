#include "app/bench/scaling_bench.h"

#include "camera/path_generator.h"
#include "vfc/cull/registry.h"
#include "vfc/math/frustum.h"

#include <algorithm>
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
                                               int repeats, const std::vector<std::string>& specs, ScalingPoint& out,
                                               uint32_t groupedAboveNodes) {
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
    if (h.nodeCount() <= groupedAboveNodes) {
        out.cell = measureCell(h, frusta, specs, repeats, nullptr);
    } else {
        // Groups of kScalingGroupSize, each with the reference; the reference's own row comes from
        // the first group.
        std::vector<std::string> rest;
        const bool hasReference = std::find(specs.begin(), specs.end(), kScalingReference) != specs.end();
        for (const std::string& s : specs)
            if (!hasReference || s != kScalingReference) rest.push_back(s);
        const size_t perGroup = hasReference ? kScalingGroupSize - 1 : kScalingGroupSize;
        out.groups = 0;
        for (size_t first = 0; first < rest.size(); first += perGroup) {
            std::vector<std::string> group(rest.begin() + static_cast<std::ptrdiff_t>(first),
                                           rest.begin() + static_cast<std::ptrdiff_t>(std::min(rest.size(), first + perGroup)));
            if (hasReference) group.insert(group.begin(), kScalingReference);
            BenchCell cell = measureCell(h, frusta, group, repeats, nullptr);
            if (out.groups++ == 0) {
                out.cell = std::move(cell);
            } else {
                for (VariantMeasurement& v : cell.variants)
                    if (v.spec != kScalingReference) out.cell.variants.push_back(std::move(v));
            }
        }
        // Report rows in the order asked for.
        std::vector<VariantMeasurement> ordered;
        for (const std::string& s : specs)
            for (VariantMeasurement& v : out.cell.variants)
                if (v.spec == s) ordered.push_back(std::move(v));
        out.cell.variants = std::move(ordered);
    }
    out.cell.scene = std::string(scalingFamilyName(family));
    out.cell.path = "general walk";
    return std::nullopt;
}

}  // namespace vfc
