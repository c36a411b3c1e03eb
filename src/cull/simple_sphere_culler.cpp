// Section 2.4: "Simple" sphere culling in view space. The side planes pass through the origin
// (d = 0) with one zero normal component, near/far normals are (0, 0, +-1). Simple uses the
// symmetric frustum's shared normal components; Simple + Octant tests only the three outer
// planes of the octant holding the centre (exact for spheres); Simple + Non-symmetric handles any
// frustum. Our node volumes are already in world space, so footnote 7's combined matrix per node
// is the view matrix alone.
#include "cull/baseline_cullers.h"
#include "cull/stateless_culler.h"

namespace vfc {
namespace {

using SphereData = SphereKind::Data;

// The view-space frustum, prepared once per frame from the frustum's exact description. Only the
// normals are needed: the side planes pass through the eye, and near/far are at -nearD / -farD.
struct ViewSpaceFrame {
    glm::mat4 view;                              // world -> view
    std::array<glm::vec3, kPlaneCount> normals;  // plane normals in view space
    float nearD, farD;
    float midZ;  // view z of the frustum's middle depth, where the octant splits near from far
};

ViewSpaceFrame prepareViewSpaceFrame(const Frustum& f) {
    ViewSpaceFrame v;
    v.view = glm::mat4(f.exactView);
    const glm::dmat3 rotation(f.exactView);
    for (int i = 0; i < kPlaneCount; ++i) v.normals[i] = glm::vec3(rotation * glm::dvec3(f.exactPlanes[i]));
    v.nearD = static_cast<float>(f.projection.nearDist);
    v.farD = static_cast<float>(f.projection.farDist);
    v.midZ = -static_cast<float>((f.projection.nearDist + f.projection.farDist) * 0.5);
    return v;
}

// Verdict from one plane distance; returns true when the sphere is OUTSIDE.
struct PlaneVerdict {
    float slack;
    bool straddles = false;
    inline bool outside(float dist, float r) {
        if (dist - r > slack) return true;
        if (!(dist + r <= -slack)) straddles = true;
        return false;
    }
};

class SimpleSphereCuller final : public StatelessCuller<SphereData> {
public:
    explicit SimpleSphereCuller(SimpleSphereVariant v)
        : StatelessCuller(v == SimpleSphereVariant::Symmetric ? "simple-sphere"
                          : v == SimpleSphereVariant::Octant  ? "simple-sphere-octant"
                                                              : "simple-sphere-nonsym"),
          variant_(v) {}

private:
    VFC_STATELESS_DISPATCH

    template <bool kCount>
    void runImpl(const Frustum& f, VisibleSet& out, CullStats* stats) {
        // The symmetric variants need a symmetric frustum; on an off-axis one they fall back to
        // the general form (correctness first).
        const ViewSpaceFrame vf = prepareViewSpaceFrame(f);
        if (!f.projection.symmetric() || variant_ == SimpleSphereVariant::NonSymmetric)
            return runNonSymmetric<kCount>(vf, f.slack, out, stats);
        if (variant_ == SimpleSphereVariant::Octant) return runSymmetric<kCount, true>(vf, f.slack, out, stats);
        return runSymmetric<kCount, false>(vf, f.slack, out, stats);
    }

    template <bool kCount, bool kOctant>
    void runSymmetric(const ViewSpaceFrame& vf, float slack, VisibleSet& out, CullStats* stats) {
        const glm::mat4 v = vf.view;
        // Right plane normal (a, 0, b); left is (-a, 0, b). Top (0, c, e); bottom (0, -c, e).
        const float a = vf.normals[kRight].x, b = vf.normals[kRight].z;
        const float c = vf.normals[kTop].y, e = vf.normals[kTop].z;
        const float nearD = vf.nearD, farD = vf.farD, mid = vf.midZ;
        uint64_t tests = 0, octants = 0;
        auto test = [&](uint32_t i, uint8_t, uint8_t&) -> Classification {
            const glm::vec4 s = data_.sphere[i];
            const glm::vec3 p = glm::vec3(v * glm::vec4(glm::vec3(s), 1.0f));
            const float r = s.w;
            PlaneVerdict pv{slack};
            const float ax = a * p.x, bz = b * p.z, cy = c * p.y, ez = e * p.z;
            if constexpr (kOctant) {
                if constexpr (kCount) tests += 3, ++octants;
                if (pv.outside(p.x >= 0 ? ax + bz : bz - ax, r)) return Classification::Outside;
                if (pv.outside(p.y >= 0 ? cy + ez : ez - cy, r)) return Classification::Outside;
                if (pv.outside(p.z < mid ? -p.z - farD : p.z + nearD, r)) return Classification::Outside;
            } else {
                if constexpr (kCount) tests += 6;
                if (pv.outside(bz - ax, r) || pv.outside(ax + bz, r) || pv.outside(p.z + nearD, r) ||
                    pv.outside(-p.z - farD, r) || pv.outside(cy + ez, r) || pv.outside(ez - cy, r))
                    return Classification::Outside;
            }
            return pv.straddles ? Classification::Intersecting : Classification::Inside;
        };
        traverseHierarchy<false, kCount>(topology_, test, out, stats);
        if constexpr (kCount) stats->planeTests += tests, stats->octantUses += octants;
    }

    template <bool kCount>
    void runNonSymmetric(const ViewSpaceFrame& vf, float slack, VisibleSet& out, CullStats* stats) {
        const glm::mat4 v = vf.view;
        const auto& vn = vf.normals;
        const float lx = vn[kLeft].x, lz = vn[kLeft].z, rx = vn[kRight].x, rz = vn[kRight].z;
        const float by = vn[kBottom].y, bz = vn[kBottom].z, ty = vn[kTop].y, tz = vn[kTop].z;
        const float nearD = vf.nearD, farD = vf.farD;
        uint64_t tests = 0;
        auto test = [&](uint32_t i, uint8_t, uint8_t&) -> Classification {
            const glm::vec4 s = data_.sphere[i];
            const glm::vec3 p = glm::vec3(v * glm::vec4(glm::vec3(s), 1.0f));
            const float r = s.w;
            PlaneVerdict pv{slack};
            if constexpr (kCount) tests += 6;
            if (pv.outside(lx * p.x + lz * p.z, r) || pv.outside(rx * p.x + rz * p.z, r) ||
                pv.outside(p.z + nearD, r) || pv.outside(-p.z - farD, r) || pv.outside(ty * p.y + tz * p.z, r) ||
                pv.outside(by * p.y + bz * p.z, r))
                return Classification::Outside;
            return pv.straddles ? Classification::Intersecting : Classification::Inside;
        };
        traverseHierarchy<false, kCount>(topology_, test, out, stats);
        if constexpr (kCount) stats->planeTests += tests;
    }

    SimpleSphereVariant variant_;
};

}  // namespace

std::unique_ptr<Culler> makeSimpleSphereCuller(SimpleSphereVariant v) { return std::make_unique<SimpleSphereCuller>(v); }

}  // namespace vfc
