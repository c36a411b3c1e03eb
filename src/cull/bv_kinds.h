#pragma once
// The bounding-volume kinds the paper's culler is instantiated for. Each kind lays out its hot
// per-node data at bind time and answers, for one plane, the range [lo, hi] of n.x over the
// volume (without the plane offset): lo is the n-vertex value, hi the p-vertex value.
//
// Empty and non-finite volumes are stored as NaN: every comparison with NaN is false, so such a
// node is never OUTSIDE and never inside a plane, i.e. always INTERSECTING (never culled).

#include "cull/vfc_frame.h"
#include "vfc/scene/cull_hierarchy.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace vfc {

inline constexpr float kHotNaN = std::numeric_limits<float>::quiet_NaN();

inline glm::vec4 hotSphere(const Sphere& s) {
    return (s.empty() || !isFinite(s)) ? glm::vec4(kHotNaN) : glm::vec4(s.center, s.radius);
}

// The node spheres as (centre, radius).
inline std::vector<glm::vec4> buildHotSpheres(const CullHierarchy& h) {
    std::vector<glm::vec4> out(h.nodeCount());
    for (uint32_t i = 0; i < h.nodeCount(); ++i) out[i] = hotSphere(h.sphere[i]);
    return out;
}

// Per-node records filled the same way for every kind that keeps one record per node: all of
// them at bind time, only the refitted ones after a refit. Self gives resize(n) and set(h, i).
template <class Self>
struct PerNodeRecords {
    void build(const CullHierarchy& h) {
        Self& self = static_cast<Self&>(*this);
        self.resize(h.nodeCount());
        for (uint32_t i = 0; i < h.nodeCount(); ++i) self.set(h, i);
    }
    void update(const CullHierarchy& h, std::span<const uint32_t> changed) {
        for (const uint32_t i : changed) static_cast<Self&>(*this).set(h, i);
    }
};

// The octant test needs a sphere around the volume actually tested (the node's own sphere need
// not contain its box): each box kind keeps the circumscribed sphere of each node's box.

// The paper's basic box test along n: the n- and p-vertex from the signs of the normal, for a box
// stored as its minimum at b[0..2] and its maximum at b[kMax..kMax + 2]. AabbKind and the k-DOPs'
// box part share it, so that their bounds agree bit for bit.
template <int kMax>
inline void basicBoxRange(const float* b, const glm::vec3& n, float& lo, float& hi) {
    const float nx = n.x >= 0 ? b[0] : b[kMax], px = n.x >= 0 ? b[kMax] : b[0];
    const float ny = n.y >= 0 ? b[1] : b[kMax + 1], py = n.y >= 0 ? b[kMax + 1] : b[1];
    const float nz = n.z >= 0 ? b[2] : b[kMax + 2], pz = n.z >= 0 ? b[kMax + 2] : b[2];
    lo = n.x * nx + n.y * ny + n.z * nz;
    hi = n.x * px + n.y * py + n.z * pz;
}

struct AabbKind {
    static constexpr const char* kName = "vfc-aabb";
    static constexpr bool kOctantNeedsRadiusCheck = true;
    struct Data : PerNodeRecords<Data> {
        std::vector<std::array<float, 6>> box;  // min.xyz, max.xyz
        std::vector<glm::vec4> sphere;
        void resize(size_t n) {
            box.resize(n);
            sphere.resize(n);
        }
        void set(const CullHierarchy& h, uint32_t i) {
            const Aabb& b = h.aabb[i];
            if (b.empty() || !isFinite(b)) box[i].fill(kHotNaN);
            else box[i] = {b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z};
            sphere[i] = hotSphere(sphereAround(b));
        }
    };
    template <bool kPrecomputedNp>
    static inline void extent(const Data& d, uint32_t i, const PlaneRecord& pl, float& lo, float& hi) {
        const float* b = d.box[i].data();
        const glm::vec3& n = pl.n;
        if constexpr (kPrecomputedNp) {
            const auto& ni = pl.nIndex;
            const auto& pi = pl.pIndex;
            lo = n.x * b[ni[0]] + n.y * b[ni[1]] + n.z * b[ni[2]];
            hi = n.x * b[pi[0]] + n.y * b[pi[1]] + n.z * b[pi[2]];
        } else {
            basicBoxRange<3>(b, n, lo, hi);
        }
    }
    static inline glm::vec4 boundingSphere(const Data& d, uint32_t i) { return d.sphere[i]; }
};

struct ObbKind {
    static constexpr const char* kName = "vfc-obb";
    static constexpr bool kOctantNeedsRadiusCheck = true;
    struct Box {
        glm::vec3 center;
        glm::vec3 axis[3];  // scaled by the half lengths
    };
    struct Data : PerNodeRecords<Data> {
        std::vector<Box> box;
        std::vector<glm::vec4> sphere;
        void resize(size_t n) {
            box.resize(n);
            sphere.resize(n);
        }
        void set(const CullHierarchy& h, uint32_t i) {
            const Obb& b = h.obb[i];
            if (b.empty() || !isFinite(b)) {
                box[i] = Box{glm::vec3(kHotNaN), {glm::vec3(kHotNaN), glm::vec3(kHotNaN), glm::vec3(kHotNaN)}};
            } else {
                box[i] = Box{b.center, {b.axes[0] * b.half.x, b.axes[1] * b.half.y, b.axes[2] * b.half.z}};
            }
            sphere[i] = hotSphere(sphereAround(b));
        }
    };
    template <bool>
    static inline void extent(const Data& d, uint32_t i, const PlaneRecord& pl, float& lo, float& hi) {
        const Box& b = d.box[i];
        const glm::vec3& n = pl.n;
        // Projection of the normal on the box axes (section 2.3): +9 mul, +3 add per plane.
        const float r = std::fabs(glm::dot(n, b.axis[0])) + std::fabs(glm::dot(n, b.axis[1])) +
                        std::fabs(glm::dot(n, b.axis[2]));
        const float s = glm::dot(n, b.center);
        lo = s - r;
        hi = s + r;
    }
    static inline glm::vec4 boundingSphere(const Data& d, uint32_t i) { return d.sphere[i]; }
};

struct SphereKind {
    static constexpr const char* kName = "vfc-sphere";
    // For a sphere the three outer planes decide exactly (mirror symmetry of the frustum).
    static constexpr bool kOctantNeedsRadiusCheck = false;
    struct Data {
        std::vector<glm::vec4> sphere;
        void build(const CullHierarchy& h) { sphere = buildHotSpheres(h); }
        void update(const CullHierarchy& h, std::span<const uint32_t> changed) {
            for (const uint32_t i : changed) sphere[i] = hotSphere(h.sphere[i]);
        }
    };
    template <bool>
    static inline void extent(const Data& d, uint32_t i, const PlaneRecord& pl, float& lo, float& hi) {
        const glm::vec4& s = d.sphere[i];
        const float c = glm::dot(pl.n, glm::vec3(s));
        lo = c - s.w;
        hi = c + s.w;
    }
    static inline glm::vec4 boundingSphere(const Data& d, uint32_t i) { return d.sphere[i]; }
};

}  // namespace vfc
