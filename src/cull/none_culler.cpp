// The reference "culler" that hides nothing: every leaf is visible.
#include "cull/baseline_cullers.h"
#include "cull/traversal.h"

namespace vfc {
namespace {

class NoneCuller final : public Culler {
public:
    void bind(const CullHierarchy& h) override { h_ = &h; }
    void invalidate() override {}
    // Nothing is tested, so no node has a verdict.
    void recordVerdicts(std::vector<uint8_t>*) override {}
    [[nodiscard]] std::string spec() const override { return "none"; }

protected:
    void cullView(const Frustum&, VisibleSet& out, CullStats* stats) override {
        out.clear();
        if (h_->leafCount() > 0) out.addRange(0, h_->leafCount());
        if (stats) countVisible(*h_, out, *stats);
    }

private:
    const CullHierarchy* h_ = nullptr;
};

}  // namespace

std::unique_ptr<Culler> makeNoneCuller() { return std::make_unique<NoneCuller>(); }

}  // namespace vfc
