// Beyond the paper, the no-hierarchy reference point: every leaf's AABB against the six planes in
// one batch (eight boxes per AVX2 instruction), results as one bit per leaf, turned into leaf
// ranges. It classifies OUTSIDE or not: a leaf is never reported INSIDE.
#include "cull/baseline_cullers.h"
#include "cull/bit_runs.h"
#include "cull/flat_boxes.h"
#include "cull/traversal.h"
#include "vfc/cull/simd_level.h"

namespace vfc {
namespace {

using FlatCullFn = void (*)(const FlatBoxes&, const WidePlanes&, uint64_t*);

FlatCullFn flatCullFor(SimdLevel level) {
    switch (level) {
        case SimdLevel::Avx2: return &flatCullAvx2;
        case SimdLevel::Sse2: return &flatCullSse2;
        case SimdLevel::Scalar: break;
    }
    return &flatCullScalar;
}

class FlatAabbCuller final : public Culler {
public:
    void bind(const CullHierarchy& h) override {
        hierarchy_ = &h;
        boxes_.build(h);
        words_.assign(boxes_.paddedCount / 64, 0);
        kernel_ = flatCullFor(activeSimdLevel());
    }
    void invalidate() override {}
    [[nodiscard]] std::string spec() const override { return "flat-aabb"; }
    void recordVerdicts(std::vector<uint8_t>* v) override { verdicts_ = v; }

private:
    void cullView(const Frustum& f, VisibleSet& out, CullStats* stats) override {
        out.clear();
        kernel_(boxes_, makeWidePlanes(f), words_.data());
        appendBitRuns(words_, boxes_.count, out);
        if (!stats) return;
        const CullHierarchy& h = *hierarchy_;
        countVisible(h, out, *stats);
        stats->nodesVisited = h.leafCount();
        stats->planeTests = uint64_t{h.leafCount()} * kPlaneCount;
        stats->intersecting = stats->visibleLeaves;
        stats->outside = h.leafCount() - stats->visibleLeaves;
        if (verdicts_) {
            verdicts_->assign(h.nodeCount(), kNotVisited);
            for (uint32_t leaf = 0; leaf < h.leafCount(); ++leaf) {
                const bool visible = (words_[leaf / 64] >> (leaf % 64)) & 1u;
                (*verdicts_)[h.leafNode[leaf]] =
                    static_cast<uint8_t>(visible ? Classification::Intersecting : Classification::Outside);
            }
        }
    }

    const CullHierarchy* hierarchy_ = nullptr;
    FlatBoxes boxes_;
    std::vector<uint64_t> words_;
    FlatCullFn kernel_ = &flatCullScalar;
    std::vector<uint8_t>* verdicts_ = nullptr;
};

}  // namespace

std::unique_ptr<Culler> makeFlatAabbCuller() { return std::make_unique<FlatAabbCuller>(); }

}  // namespace vfc
