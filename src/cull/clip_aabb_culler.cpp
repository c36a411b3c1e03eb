// DirectModel's culler (section 4): transform the eight AABB corners into homogeneous clip space
// and classify them with outcodes. An honest implementation: the corner transform is factored per
// axis (24 multiplies instead of 72+), built with the same flags as every other culler.
#include "cull/baseline_cullers.h"
#include "cull/stateless_culler.h"

#include <cfloat>

namespace vfc {
namespace {

// What the clip-space test needs, prepared once per frame from the frustum's exact description.
struct ClipFrame {
    glm::mat4 viewProjection;  // world -> clip
    // Clip-space counterpart of the frustum's `slack` per plane, in the order of the clip-space
    // tests x - w, -x - w, y - w, -y - w, z - w, -z - w (right, left, top, bottom, far, near): each
    // of those values is the plane distance times that plane's scale, plus its own rounding.
    std::array<float, kPlaneCount> guard;
};

ClipFrame prepareClipFrame(const Frustum& f) {
    ClipFrame fr;
    const glm::dmat4 vp = f.projection.matrix() * f.exactView;
    fr.viewProjection = glm::mat4(vp);
    // coordinateBound holds the (float) bound the slack was sized for, so this is that same double.
    const double bound = f.coordinateBound;
    // Each test is (row_k -+ row_3) . X, the plane distance scaled by that combination's normal
    // length. The guard is the world slack at that scale plus the rounding of computing x and w.
    auto row = [&](int r) { return glm::dvec4(vp[0][r], vp[1][r], vp[2][r], vp[3][r]); };
    const glm::dvec4 w = row(3);
    for (int k = 0; k < kPlaneCount; ++k) {
        const glm::dvec4 combo = (k % 2 == 0 ? row(k / 2) : -row(k / 2)) - w;
        const double scale = glm::length(glm::dvec3(combo));
        const glm::dvec4 absRow = glm::abs(row(k / 2)) + glm::abs(w);
        const double magnitude = (absRow.x + absRow.y + absRow.z) * bound + absRow.w;
        fr.guard[k] = static_cast<float>(scale * f.slack + 32.0 * FLT_EPSILON * magnitude);
    }
    return fr;
}

class ClipAabbCuller final : public StatelessCuller<AabbKind::Data> {
public:
    ClipAabbCuller() : StatelessCuller("clip-aabb") {}

private:
    VFC_STATELESS_DISPATCH

    template <bool kCount>
    void runImpl(const Frustum& f, VisibleSet& out, CullStats* stats) {
        cullWith<kCount>(prepareClipFrame(f), out, stats);
    }

    // The node loop, out of line: inlined next to the frame's preparation, GCC gives it worse
    // registers (about 1% more instructions per node than reading the frame through a reference).
    template <bool kCount>
    [[gnu::noinline]] void cullWith(const ClipFrame& fr, VisibleSet& out, CullStats* stats) {
        const glm::mat4& m = fr.viewProjection;
        const std::array<float, kPlaneCount> g = fr.guard;
        const auto& boxes = data_.box;
        uint64_t tests = 0;
        auto test = [&](uint32_t i, uint8_t, uint8_t&) -> Classification {
            const float* b = boxes[i].data();
            if (b[0] != b[0]) return Classification::Intersecting;  // NaN: never culled
            if constexpr (kCount) tests += kPlaneCount;
            const glm::vec4 x0 = m[0] * b[0], x1 = m[0] * b[3];
            const glm::vec4 y0 = m[1] * b[1], y1 = m[1] * b[4];
            const glm::vec4 z0 = m[2] * b[2] + m[3], z1 = m[2] * b[5] + m[3];
            // outAll: planes every corner is outside of; anyOut: some corner is not safely inside
            // every plane. The per-plane guards make both conservative against rounding.
            uint32_t outAll = 0x3f, anyOut = 0;
            for (int k = 0; k < 8; ++k) {
                const glm::vec4 c = ((k & 1) ? x1 : x0) + ((k & 2) ? y1 : y0) + ((k & 4) ? z1 : z0);
                const float v[6] = {c.x - c.w, -c.x - c.w, c.y - c.w, -c.y - c.w, c.z - c.w, -c.z - c.w};
                uint32_t out = 0, notInside = 0;
                for (int p = 0; p < 6; ++p) {
                    out |= (v[p] > g[p] ? 1u : 0u) << p;
                    notInside |= !(v[p] <= -g[p]) ? 1u : 0u;
                }
                outAll &= out;
                anyOut |= notInside;
            }
            if (outAll) return Classification::Outside;
            return anyOut ? Classification::Intersecting : Classification::Inside;
        };
        traverseHierarchy<false, kCount>(topology_, test, out, stats);
        if constexpr (kCount) stats->planeTests += tests;
    }
};

}  // namespace

std::unique_ptr<Culler> makeClipAabbCuller() { return std::make_unique<ClipAabbCuller>(); }

}  // namespace vfc
