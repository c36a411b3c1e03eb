// Beyond the paper: the AABB test as centre/extent (s = n.c + d, r = |n|.e) against all six
// planes at once in SIMD lanes, with no per-plane branch. One branch per node remains (OUTSIDE /
// INSIDE / recurse). Masking and plane-coherency have nothing left to save here: every plane costs
// the same lane. Same traversal skeleton and hot box layout as every other culler.
#include "cull/baseline_cullers.h"
#include "cull/center_extent_walk.h"
#include "cull/stateless_culler.h"

namespace vfc {

void walkCenterExtent(HotTopology& topology, const CenterExtentData& data, const PlaneLanes& lanes,
                      VisibleSet& out) {
    const CenterExtentTest boxTest(lanes);
    const CenterExtent* boxes = data.box.data();
    auto test = [&](uint32_t i, uint8_t, uint8_t&) { return boxTest.classify(boxes[i]); };
    traverseHierarchy<false, false>(topology, test, out, nullptr);
}

namespace {

class SimdAabbCuller final : public StatelessCuller<CenterExtentData> {
public:
    SimdAabbCuller() : StatelessCuller("simd-aabb") {}

private:
    VFC_STATELESS_DISPATCH

    template <bool kCount>
    void runImpl(const Frustum& f, VisibleSet& out, CullStats* stats) {
        if constexpr (!kCount) {
            walkCenterExtent(topology_, data_, planeLanes(f), out);
        } else {
            const PlaneLanes lanes = planeLanes(f);  // the test keeps a reference to it
            const CenterExtentTest boxTest(lanes);
            const CenterExtent* boxes = data_.box.data();
            uint64_t visited = 0;
            auto test = [&](uint32_t i, uint8_t, uint8_t&) -> Classification {
                ++visited;
                return boxTest.classify(boxes[i]);
            };
            traverseHierarchy<false, true>(topology_, test, out, stats);
            stats->planeTests += visited * kPlaneCount;
        }
    }
};

}  // namespace

std::unique_ptr<Culler> makeSimdAabbCuller() { return std::make_unique<SimdAabbCuller>(); }

}  // namespace vfc
