// DirectModel's culler (section 4): transform the eight AABB corners into homogeneous clip space
// and classify them with outcodes. An honest implementation: the corner transform is factored per
// axis (24 multiplies instead of 72+), built with the same flags as every other culler.
#include "cull/baseline_cullers.h"
#include "cull/stateless_culler.h"

namespace vfc {
namespace {

class ClipAabbCuller final : public StatelessCuller<AabbKind::Data> {
public:
    ClipAabbCuller() : StatelessCuller("clip-aabb") {}

private:
    VFC_STATELESS_DISPATCH

    template <bool kCount>
    void runImpl(const Frustum& f, VisibleSet& out, CullStats* stats) {
        const glm::mat4& m = f.viewProjection;
        const std::array<float, kPlaneCount> g = f.clipGuard;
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
