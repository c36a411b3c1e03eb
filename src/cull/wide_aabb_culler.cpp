// Beyond the paper: the hierarchy collapsed into a 4- or 8-wide tree, one node visit testing all
// its children's AABBs against each plane in SIMD lanes, with masking per lane (a child inside a
// plane passes it on) and the INSIDE shortcut. docs/culling.md "Wide hierarchies and the flat
// batch".
#include "cull/baseline_cullers.h"
#include "cull/wide_kernels.h"
#include "vfc/cull/simd_level.h"

#include <string>

namespace vfc {
namespace {

template <int W>
WideCullFns<W> wideCullFor(SimdLevel level) {
    if constexpr (W == 8) {
        if (level == SimdLevel::Avx2) return wideCullAvx2();
    }
    return level == SimdLevel::Scalar ? wideCullScalar<W>() : wideCullSse2<W>();
}

template <int W>
class WideAabbCuller final : public Culler {
public:
    void bind(const CullHierarchy& h) override {
        hierarchy_ = &h;
        tree_.build(h);
        stack_.resize(tree_.maxStackDepth);
        fns_ = wideCullFor<W>(activeSimdLevel());
    }
    void invalidate() override {}
    [[nodiscard]] std::string spec() const override { return "wide" + std::to_string(W) + "-aabb"; }
    void recordVerdicts(std::vector<uint8_t>* v) override { verdicts_ = v; }

private:
    void cullView(const Frustum& f, VisibleSet& out, CullStats* stats) override {
        const WidePlanes planes = makeWidePlanes(f);
        if (!stats) {
            fns_.fast(tree_, stack_.data(), planes, out, nullptr, nullptr);
            return;
        }
        uint8_t* verdicts = nullptr;
        if (verdicts_) {
            verdicts_->assign(hierarchy_->nodeCount(), kNotVisited);
            verdicts = verdicts_->data();
        }
        fns_.counting(tree_, stack_.data(), planes, out, stats, verdicts);
        countVisible(*hierarchy_, out, *stats);
    }

    const CullHierarchy* hierarchy_ = nullptr;
    WideTree<W> tree_;
    std::vector<WideStackEntry> stack_;
    WideCullFns<W> fns_{};
    std::vector<uint8_t>* verdicts_ = nullptr;
};

}  // namespace

std::unique_ptr<Culler> makeWideAabbCuller(int width) {
    if (width == 8) return std::make_unique<WideAabbCuller<8>>();
    return std::make_unique<WideAabbCuller<4>>();
}

}  // namespace vfc
