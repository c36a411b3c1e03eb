// Beyond the paper, the no-hierarchy reference point: every leaf's AABB against the six planes in
// one batch (eight boxes per AVX2 instruction), results as one bit per leaf, turned into leaf
// ranges. It classifies OUTSIDE or not: a leaf is never reported INSIDE.
#include "cull/baseline_cullers.h"
#include "cull/flat_boxes.h"
#include "cull/traversal.h"
#include "vfc/cull/simd_level.h"

#include <bit>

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

// Appends the runs of set bits of `words` (bit i = leaf i, leaves below `count`) as ranges.
void appendBitRuns(const std::vector<uint64_t>& words, uint32_t count, VisibleSet& out) {
    for (uint32_t w = 0; w < words.size(); ++w) {
        uint64_t bits = words[w];
        const uint32_t base = w * 64;
        if (count - base < 64) bits &= (uint64_t{1} << (count - base)) - 1;
        while (bits) {
            const int start = std::countr_zero(bits);
            const int run = std::countr_one(bits >> start);
            out.addRange(base + start, base + start + run);
            if (start + run == 64) break;
            bits &= ~uint64_t{0} << (start + run);
        }
    }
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
