#pragma once
// The paper's culler (section 2.1): the basic intersection test with plane-coherency, octant
// test, masking and TR coherency, each switchable at run time. Every combination of options is
// its own instantiation of cullWith<>, picked from a table, so a disabled option costs nothing.

#include "cull/bv_kinds.h"
#include "cull/dop_kinds.h"
#include "vfc/cull/culler.h"
#include "cull/traversal.h"
#include "vfc/cull/vfc_options.h"

#include <memory>

namespace vfc {

// Per-node temporal caches, separate arrays so a combination reads only what it uses.
struct TrEntry {
    // plane 0-5: OUTSIDE that plane by `distance` minus the epoch's deltaD at caching time.
    // kTrInside: INSIDE every plane, `distance` the normalized margin (see MotionFrame).
    float distance;
    uint32_t epochPlane;  // epoch << 3 | plane
};
inline constexpr uint32_t kTrInside = 7;

template <class Kind>
class VfcCuller final : public Culler {
public:
    explicit VfcCuller(uint32_t options);
    void bind(const CullHierarchy& h) override;
    void invalidate() override;
    void volumesChanged(const CullHierarchy& h, std::span<const uint32_t> changed) override;
    [[nodiscard]] std::string spec() const override;
    void recordVerdicts(std::vector<uint8_t>* v) override { state_.topology.verdicts = v; }
    // Which options this kind supports (n/p indices only make sense for AABBs).
    static constexpr uint32_t kAllowedOptions =
        std::is_same_v<Kind, AabbKind> ? kAllVfcOptions : (kAllVfcOptions & ~kPrecomputedNp);
    // Plane order tested when no plane is cached (default: Performer's).
    void setBaseOrder(const std::array<uint8_t, kPlaneCount>& order) { baseOrder_ = order; }

    // Internal state, public for the instantiations in vfc_culler_impl.h.
    struct State {
        HotTopology topology;
        typename Kind::Data data;
        std::vector<uint8_t> cachedPlane;  // plane-coherency: last rejecting plane, or kNoPlane
        std::vector<TrEntry> tr;
        VfcFrame frame;
        TemporalCoherence motion;
    };

protected:
    void cullView(const Frustum& f, VisibleSet& out, CullStats* stats) override;

private:
    uint32_t options_;
    std::array<uint8_t, kPlaneCount> baseOrder_ = kPerformerPlaneOrder;
    State state_;
};

std::unique_ptr<Culler> makeVfcAabbCuller(uint32_t options);
std::unique_ptr<Culler> makeVfcObbCuller(uint32_t options);
std::unique_ptr<Culler> makeVfcSphereCuller(uint32_t options);
std::unique_ptr<Culler> makeVfcDop14Culler(uint32_t options);
std::unique_ptr<Culler> makeVfcDop18Culler(uint32_t options);

}  // namespace vfc
