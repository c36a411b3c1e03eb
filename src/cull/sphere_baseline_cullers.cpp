// The sphere baselines of section 4: Cosmo3D's exact culler and Performer's plane loop.
#include "cull/baseline_cullers.h"
#include "cull/stateless_culler.h"

#include <algorithm>
#include <cfloat>

namespace vfc {
namespace {

using SphereData = SphereKind::Data;

// Squared distance from p to segment [a, b].
inline float segmentDistanceSq(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
    const glm::vec3 ab = b - a;
    const float t = std::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), FLT_MIN), 0.0f, 1.0f);
    const glm::vec3 q = a + ab * t - p;
    return glm::dot(q, q);
}

class ExactSphereCuller final : public StatelessCuller<SphereData> {
public:
    ExactSphereCuller() : StatelessCuller("exact-sphere") {}

private:
    VFC_STATELESS_DISPATCH

    template <bool kCount>
    void runImpl(const Frustum& f, VisibleSet& out, CullStats* stats) {
        const auto& pl = f.planes;
        const float slack = f.slack;
        std::array<glm::vec3, 8> corner;
        for (int k = 0; k < 8; ++k) corner[k] = glm::vec3(f.exactCorners[k]);
        static constexpr int kEdges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                              {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
        uint64_t tests = 0, exact = 0;
        // Distance from c to the frustum when c is outside `outsideMask`'s planes: the nearest
        // point is on a face whose plane c is outside (when its projection stays inside the other
        // planes) or on an edge.
        auto distanceSq = [&](const glm::vec3& c, const float (&dist)[6], uint32_t outsideMask) {
            float best = FLT_MAX;
            for (int p = 0; p < kPlaneCount; ++p) {
                if (!((outsideMask >> p) & 1u)) continue;
                const glm::vec3 q = c - pl[p].n * dist[p];
                bool within = true;
                for (int o = 0; o < kPlaneCount && within; ++o)
                    if (o != p && glm::dot(pl[o].n, q) + pl[o].d > slack) within = false;
                if (within) best = std::min(best, dist[p] * dist[p]);
            }
            for (const auto& e : kEdges) best = std::min(best, segmentDistanceSq(c, corner[e[0]], corner[e[1]]));
            return best;
        };
        auto test = [&](uint32_t i, uint8_t, uint8_t&) -> Classification {
            const glm::vec4 s = data_.sphere[i];
            const glm::vec3 c{s};
            float dist[6];
            bool allInside = true;
            uint32_t centerOutside = 0;
            for (int p = 0; p < kPlaneCount; ++p) {
                dist[p] = glm::dot(pl[p].n, c) + pl[p].d;
                if constexpr (kCount) ++tests;
                if (dist[p] - s.w > slack) return Classification::Outside;
                if (!(dist[p] + s.w <= -slack)) allInside = false;
                if (dist[p] > 0) centerOutside |= 1u << p;
            }
            if (allInside) return Classification::Inside;
            if (!centerOutside) return Classification::Intersecting;  // also NaN
            if constexpr (kCount) ++exact;
            const float r = s.w + slack;
            return distanceSq(c, dist, centerOutside) > r * r ? Classification::Outside
                                                               : Classification::Intersecting;
        };
        traverseHierarchy<false, kCount>(topology_, test, out, stats);
        if constexpr (kCount) {
            stats->planeTests += tests;
            stats->exactTests += exact;
        }
    }
};

class PlaneSphereCuller final : public StatelessCuller<SphereData> {
public:
    PlaneSphereCuller() : StatelessCuller("plane-sphere") {}

private:
    VFC_STATELESS_DISPATCH

    template <bool kCount>
    void runImpl(const Frustum& f, VisibleSet& out, CullStats* stats) {
        std::array<Plane, kPlaneCount> pl;
        for (int j = 0; j < kPlaneCount; ++j) pl[j] = f.planes[kPerformerPlaneOrder[j]];
        const float slack = f.slack;
        uint64_t tests = 0;
        auto test = [&](uint32_t i, uint8_t, uint8_t&) -> Classification {
            const glm::vec4 s = data_.sphere[i];
            bool allInside = true;
            for (int p = 0; p < kPlaneCount; ++p) {
                const float d = glm::dot(pl[p].n, glm::vec3(s)) + pl[p].d;
                if constexpr (kCount) ++tests;
                if (d - s.w > slack) return Classification::Outside;
                if (!(d + s.w <= -slack)) allInside = false;
            }
            return allInside ? Classification::Inside : Classification::Intersecting;
        };
        traverseHierarchy<false, kCount>(topology_, test, out, stats);
        if constexpr (kCount) stats->planeTests += tests;
    }
};

}  // namespace

std::unique_ptr<Culler> makeExactSphereCuller() { return std::make_unique<ExactSphereCuller>(); }
std::unique_ptr<Culler> makePlaneSphereCuller() { return std::make_unique<PlaneSphereCuller>(); }

}  // namespace vfc
