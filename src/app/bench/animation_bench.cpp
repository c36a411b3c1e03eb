#include "app/bench/animation_bench.h"

#include "vfc/cull/registry.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>

namespace vfc {
namespace {

using Clock = std::chrono::steady_clock;

double microsSince(Clock::time_point t0, Clock::time_point t1) {
    return std::chrono::duration<double, std::micro>(t1 - t0).count();
}

// One variant's own hierarchy (it refits only the volumes it reads) and culler.
struct Runner {
    AnimatedVariant* variant;
    CullHierarchy h;
    std::unique_ptr<Culler> culler;
};

}  // namespace

std::vector<std::string> defaultAnimationSpecs() {
    return {"vfc-aabb:pc,oct,mask,tr", "vfc-obb:pc,oct,mask,tr", "simd-aabb", "frontier-aabb"};
}

std::optional<std::string> animatedVariants(const std::vector<std::string>& specs, std::vector<AnimatedVariant>& out) {
    out.clear();
    for (const std::string& spec : specs) {
        const CullerInfo* info = findCuller(cullerNameOf(spec));
        if (!info) return "unknown culler '" + spec + "'";
        AnimatedVariant v{spec, "", {}, {}, {}, {}, {}, {}};
        v.volumes.aabb = v.volumes.obb = v.volumes.sphere = false;
        switch (info->volume) {
            case VolumeKind::Aabb:
                v.volumes.aabb = true;
                v.refit = "AABB from vertices";
                out.push_back(v);
                v.volumes.aabbMethod = AabbRefit::LocalBox;
                v.refit = "AABB from local box";
                break;
            case VolumeKind::Obb:
            case VolumeKind::Dop14:
            case VolumeKind::Dop18:  // the k-DOPs are built around the leaves' OBBs
                v.volumes.obb = true;
                v.refit = "OBB transformed";
                break;
            case VolumeKind::Sphere:
                v.volumes.sphere = true;
                v.refit = "sphere transformed";
                break;
            case VolumeKind::None: return "--animate: " + spec + " reads no volume: nothing to refit";
        }
        out.push_back(v);
    }
    return std::nullopt;
}

float animatedCoordinateBound(const Scene& scene, const SceneHierarchy& h, int frames) {
    HierarchyRefitter refitter(scene, h, scene.animation.animatedTransforms());
    // Every refit a variant may run: all volumes with the AABBs from the vertices, and the AABBs
    // from the local boxes, which reach further once a part has turned.
    RefitVolumes localBoxes;
    localBoxes.obb = localBoxes.sphere = false;
    localBoxes.aabbMethod = AabbRefit::LocalBox;
    CullHierarchy tight = h.bvh, loose = h.bvh;
    std::vector<glm::mat4> transforms = scene.transforms, scratch;
    for (int k = 0; k < frames; ++k) {
        scene.animation.pose(k * kAnimationStepSeconds, transforms, scratch);
        refitter.refit(transforms, tight);
        refitter.refit(transforms, loose, localBoxes);
    }
    return std::max(tight.coordinateBound, loose.coordinateBound);  // refit() only grows them
}

AnimatedCell measureAnimatedCell(const Scene& scene, const SceneHierarchy& sh, const std::vector<Frustum>& frames,
                                 std::vector<AnimatedVariant> variants, int repeats) {
    AnimatedCell cell;
    cell.frames = static_cast<int>(frames.size());
    cell.nodes = sh.bvh.nodeCount();
    cell.leaves = sh.bvh.leafCount();
    cell.joints = scene.animation.joints.size();
    HierarchyRefitter refitter(scene, sh, scene.animation.animatedTransforms());
    cell.movingLeaves = refitter.movingLeafCount();
    cell.movingPoints = refitter.movingPointCount();
    cell.changedNodes = refitter.changedNodes().size();
    cell.variants = std::move(variants);
    std::vector<Runner> runners;
    for (AnimatedVariant& v : cell.variants) {
        std::string error;
        Runner r{&v, sh.bvh, createCuller(v.spec, error)};
        if (!r.culler) throw std::runtime_error(error);
        runners.push_back(std::move(r));
    }
    // Bound after the vector stops moving: a culler keeps a pointer to its hierarchy.
    for (Runner& r : runners) r.culler->bind(r.h);
    std::vector<glm::mat4> transforms = scene.transforms, scratch;
    VisibleSet visible;
    // One pass over the path: with counters (`counting`) or timed phase by phase.
    auto runPath = [&](Runner& r, bool counting) {
        double leafUs = 0, ancestorUs = 0, updateUs = 0, cullUs = 0;
        r.culler->invalidate();  // every pass starts from cold temporal caches
        for (size_t k = 0; k < frames.size(); ++k) {
            scene.animation.pose(static_cast<double>(k) * kAnimationStepSeconds, transforms, scratch);
            const auto t0 = Clock::now();
            refitter.refitLeaves(transforms, r.h, r.variant->volumes);
            const auto tLeaves = Clock::now();
            const auto changed = refitter.refitAncestors(transforms, r.h, r.variant->volumes);
            const auto t1 = Clock::now();
            r.culler->volumesChanged(r.h, changed);
            const auto t2 = Clock::now();
            if (counting) {
                CullStats s;
                r.culler->cull(frames[k], visible, &s);
                r.variant->totals += s;
            } else {
                r.culler->cull(frames[k], visible, nullptr);
            }
            const auto t3 = Clock::now();
            leafUs += microsSince(t0, tLeaves), ancestorUs += microsSince(tLeaves, t1);
            updateUs += microsSince(t1, t2), cullUs += microsSince(t2, t3);
        }
        if (counting) return;
        r.variant->leafMicros.push_back(leafUs);
        r.variant->ancestorMicros.push_back(ancestorUs);
        r.variant->updateMicros.push_back(updateUs);
        r.variant->cullMicros.push_back(cullUs);
    };
    for (Runner& r : runners) runPath(r, true);
    for (int round = 0; round < repeats; ++round) {
        for (size_t k = 0; k < runners.size(); ++k) runPath(runners[(k + static_cast<size_t>(round)) % runners.size()], false);
        const auto t0 = Clock::now();
        for (size_t k = 0; k < frames.size(); ++k)
            scene.animation.pose(static_cast<double>(k) * kAnimationStepSeconds, transforms, scratch);
        cell.poseMicros.push_back(microsSince(t0, Clock::now()));
    }
    return cell;
}

}  // namespace vfc
