#pragma once
// Shared helpers for the culler tests: deterministic random frusta, volumes and hierarchies,
// and which bounding volume a culler configuration reads.

#include "math/frustum_test_support.h"
#include "vfc/cull/culler.h"
#include "vfc/cull/registry.h"
#include "vfc/cull/vfc_options.h"
#include "vfc/math/exact_classify.h"
#include "math/splitmix64.h"
#include "vfc/scene/hierarchy_builder.h"

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace vfc::test {

// SplitMix64 plus the geometric draws the culler tests need.
class Rng : public SplitMix64 {
public:
    using SplitMix64::SplitMix64;
    using SplitMix64::uniform;
    double logUniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
    int below(int n) { return static_cast<int>(SplitMix64::below(static_cast<uint32_t>(n))); }
    glm::dvec3 unitVector() {
        for (;;) {
            const double x = uniform(-1, 1), y = uniform(-1, 1), z = uniform(-1, 1);
            const glm::dvec3 v{x, y, z};
            const double l = glm::length(v);
            if (l > 1e-3 && l <= 1) return v / l;
        }
    }
    glm::dquat rotation() {
        const glm::dvec3 axis = unitVector();
        return glm::angleAxis(uniform(0, 2 * M_PI), axis);
    }
};

// A random camera: sometimes off-axis, sometimes far from the origin, with fovs from 1 to 170
// degrees and near/far ratios up to 1e5.
inline Frustum randomFrustum(Rng& rng, float coordinateBound, bool farFromOrigin, bool allowAsymmetric = true) {
    CameraPose pose;
    const double offset = farFromOrigin ? 1e5 : 0.0;
    pose.position = glm::dvec3(offset) + rng.unitVector() * rng.uniform(0, 100);
    pose.orientation = rng.rotation();
    const double nearDist = rng.logUniform(1e-3, 10);
    const double farDist = nearDist * rng.logUniform(2, 1e5);
    const double fov = glm::radians(rng.uniform(1, 170));
    Projection proj = Projection::perspective(fov, rng.logUniform(0.2, 5), nearDist, farDist);
    if (allowAsymmetric && rng.below(3) == 0) {
        const double w = proj.right - proj.left, h = proj.top - proj.bottom;
        const double sx = rng.uniform(-0.9, 0.9) * w, sy = rng.uniform(-0.9, 0.9) * h;
        proj.left += sx, proj.right += sx, proj.bottom += sy, proj.top += sy;
    }
    return mustMakeFrustum(pose, proj, coordinateBound);
}

struct TestVolumes {
    Aabb aabb;
    Obb obb;
    Sphere sphere;
};

// A volume placed relative to the frustum: inside, straddling a plane, near an edge or corner,
// around the eye, tiny or huge; the three kinds independently shaped around one centre.
inline TestVolumes randomVolumesNear(Rng& rng, const Frustum& f, bool allowHuge) {
    const glm::dvec3 eye = f.pose.position;
    const double depth = f.projection.farDist;
    glm::dvec3 center;
    switch (rng.below(5)) {
        case 0:  // anywhere in the frustum's neighbourhood
            center = eye + rng.unitVector() * rng.logUniform(1e-3, depth * 1.5);
            break;
        case 1: {  // near a frustum corner
            const glm::dvec3 c = f.exactCorners[rng.below(8)];
            center = c + rng.unitVector() * rng.logUniform(1e-4, depth * 0.05 + 1e-3);
            break;
        }
        case 2: {  // near a point on an edge
            static constexpr int kEdges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                                  {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
            const auto& e = kEdges[rng.below(12)];
            const glm::dvec3 p = glm::mix(f.exactCorners[e[0]], f.exactCorners[e[1]], rng.uniform());
            center = p + rng.unitVector() * rng.logUniform(1e-4, depth * 0.05 + 1e-3);
            break;
        }
        case 3:  // around the eye
            center = eye + rng.unitVector() * rng.logUniform(1e-4, f.projection.nearDist * 4);
            break;
        default: {  // inside, somewhere between near and far
            const glm::dvec3 a = f.exactCorners[rng.below(4)], b = f.exactCorners[4 + rng.below(4)];
            center = glm::mix(glm::mix(a, b, rng.uniform()), (a + b) * 0.5, rng.uniform());
            break;
        }
    }
    const double size = allowHuge && rng.below(4) == 0 ? rng.logUniform(1, 1e5) : rng.logUniform(1e-4, depth * 0.3 + 1e-3);
    const glm::vec3 c{center};
    TestVolumes v;
    const glm::vec3 e{float(size * rng.uniform(0.01, 1)), float(size * rng.uniform(0.01, 1)),
                      float(size * rng.uniform(0.01, 1))};
    v.aabb = Aabb{c - e, c + e};
    const glm::dmat3 r = glm::mat3_cast(rng.rotation());
    v.obb = Obb{c, glm::mat3(r), glm::vec3(float(size * rng.uniform(0.01, 1)), float(size * rng.uniform(0.01, 1)),
                                           float(size * rng.uniform(0.01, 1)))};
    v.sphere = Sphere{c, float(size * rng.uniform(0.01, 1))};
    return v;
}

inline std::unique_ptr<Culler> mustCreate(const std::string& spec) {
    std::string error;
    auto c = createCuller(spec, error);
    if (!c) throw std::runtime_error(error);
    return c;
}

// Which BV kind a culler reads, from the registry, as exactFor's index: 0 AABB, 1 OBB (also for
// the k-DOPs, built around the OBBs), 2 sphere, -1 none.
inline int volumeKindOf(const std::string& spec) {
    switch (findCuller(cullerNameOf(spec))->volume) {
        case VolumeKind::Aabb: return 0;
        case VolumeKind::Obb: return 1;
        case VolumeKind::Sphere: return 2;
        // A k-DOP encloses the leaf's OBB: every leaf whose OBB the frustum meets must be drawn.
        case VolumeKind::Dop14:
        case VolumeKind::Dop18: return 1;
        case VolumeKind::None: break;
    }
    return -1;
}

inline Classification exactFor(int kind, const Frustum& f, const CullHierarchy& h, uint32_t node) {
    switch (kind) {
        case 0: return classifyExact(f, h.aabb[node]);
        case 1: return classifyExact(f, h.obb[node]);
        default: return classifyExact(f, h.sphere[node]);
    }
}

// A k-DOP culler's inner volumes are the unions of their children's, not the node's own OBB: its
// INSIDE verdicts are checked on the leaves below (the kinds of one culler's volume are here).
inline bool volumesFromLeaves(const std::string& spec) {
    const VolumeKind v = findCuller(cullerNameOf(spec))->volume;
    return v == VolumeKind::Dop14 || v == VolumeKind::Dop18;
}

// INSIDE for `node` is exactly true: its own volume, or with `fromLeaves` every leaf below it.
inline bool exactlyInside(int kind, bool fromLeaves, const Frustum& f, const CullHierarchy& h, uint32_t node) {
    if (!fromLeaves || h.isLeaf(node)) return exactFor(kind, f, h, node) == Classification::Inside;
    for (uint32_t l = h.leafBegin[node]; l < h.leafEnd[node]; ++l)
        if (!h.aabb[h.leafNode[l]].empty() && exactFor(kind, f, h, h.leafNode[l]) != Classification::Inside) return false;
    return true;
}

// A random hierarchy of nested clusters (about leaves / 4 groups) with leaves of 8 random points.
inline CullHierarchy randomTree(Rng& rng, int leaves) {
    HierarchyBuilder b;
    std::vector<int32_t> groups{b.addGroup(HierarchyBuilder::kNoParent)};
    std::vector<glm::dvec3> centers{glm::dvec3(0)};
    std::vector<double> spans{100};
    while (static_cast<int>(groups.size()) < leaves / 4) {  // nested clusters
        const int parent = rng.below(static_cast<int>(groups.size()));
        groups.push_back(b.addGroup(groups[parent]));
        centers.push_back(centers[parent] + rng.unitVector() * spans[parent] * 0.5);
        spans.push_back(spans[parent] * 0.4);
    }
    for (int i = 0; i < leaves; ++i) {
        const int g = rng.below(static_cast<int>(groups.size()));
        const glm::dvec3 c = centers[g] + rng.unitVector() * spans[g] * rng.uniform();
        std::vector<glm::vec3> pts;
        const double size = rng.logUniform(0.05, 8);
        for (int k = 0; k < 8; ++k) pts.emplace_back(c + rng.unitVector() * size * rng.uniform());
        b.addLeaf(groups[g], pts, 12);
    }
    return b.build();
}

// A camera path of `frames` steps built from segments of one kind of motion each.
struct PathStep {
    CameraPose pose;
    Projection projection;
};

inline std::vector<PathStep> mixedPath(Rng& rng, int frames) {
    std::vector<PathStep> path;
    CameraPose pose;
    pose.position = glm::dvec3(0, 0, 60);
    Projection proj = Projection::perspective(glm::radians(60.0), 16.0 / 9.0, 0.1, 300);
    const glm::dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    while (static_cast<int>(path.size()) < frames) {
        const int kind = rng.below(8);
        const int length = 5 + rng.below(120);
        const int axis = rng.below(3);
        // Step sizes from tiny to large; "long" rotation segments exceed 180 deg - fov in total.
        const double angle = (rng.below(2) ? 1 : -1) * (kind == 6 ? glm::radians(6.0) : rng.logUniform(1e-6, 0.05));
        const glm::dvec3 move = rng.unitVector() * rng.logUniform(1e-5, 2.0);
        for (int s = 0; s < length && static_cast<int>(path.size()) < frames; ++s) {
            switch (kind) {
                case 0: case 1: case 6:  // pure rotation about one camera axis: position untouched
                    pose.orientation = pose.orientation * glm::angleAxis(angle, axes[axis]);
                    break;
                case 2: case 3:  // pure translation: orientation untouched
                    pose.position += move;
                    break;
                case 4:  // combined motion
                    pose.position += move;
                    pose.orientation = pose.orientation * glm::angleAxis(angle, glm::normalize(glm::dvec3(1, 2, 3)));
                    break;
                case 5:  // pause
                    break;
                default:  // zoom: the projection changes, which must invalidate TR caches
                    proj = Projection::perspective(glm::radians(rng.uniform(20, 100)), 16.0 / 9.0, 0.1, 300);
                    break;
            }
            // Keep the camera near the scene so that there is something to cull.
            if (glm::length(pose.position) > 150) pose.position *= 0.5;
            path.push_back({pose, proj});
        }
    }
    return path;
}

}  // namespace vfc::test
