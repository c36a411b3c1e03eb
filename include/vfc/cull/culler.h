#pragma once
// The swappable culler: one virtual call per view per frame, a hierarchy in, a visible set out.
// Never a virtual call per node (docs/architecture.md). A culler owns its per-scene state (hot data
// laid out for its test, temporal caches); bind() builds it, invalidate() drops the caches.

#include "vfc/cull/cull_stats.h"
#include "vfc/math/frustum.h"
#include "vfc/scene/cull_hierarchy.h"
#include "vfc/scene/visible_set.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace vfc {

class Culler {
public:
    virtual ~Culler() = default;
    // Builds the per-scene state for `h`, which must outlive the culler's use of it. Drops every
    // temporal cache.
    virtual void bind(const CullHierarchy& h) = 0;
    // Culls one view. `f` must have been made with a coordinateBound >= h.coordinateBound.
    // `stats` may be null: the culler then runs its non-counting instantiation (for timing).
    // Otherwise *stats is overwritten with this view's counters (cullMicros is 0; timedCull fills
    // it). Non-virtual so that no culler can get this contract wrong: cullers implement cullView.
    void cull(const Frustum& f, VisibleSet& out, CullStats* stats) {
        if (stats) *stats = CullStats{};
        cullView(f, out, stats);
    }
    // Drops every temporal cache (TR coherency, plane coherency, the frontier's cut).
    virtual void invalidate() = 0;
    // Objects moved: the volumes of the nodes `changed` (ascending) were refit in the bound
    // hierarchy `h`, whose topology is unchanged (HierarchyRefitter). Updates the culler's copy of
    // those volumes and forgets what its temporal caches knew of exactly those nodes, keeping the
    // rest. The default rebuilds all per-scene state (bind), which is always right, and slow.
    virtual void volumesChanged(const CullHierarchy& h, std::span<const uint32_t> /*changed*/) { bind(h); }
    // "vfc-aabb:pc,oct" style: the registry name plus the enabled options.
    [[nodiscard]] virtual std::string spec() const = 0;
    // When `verdicts` is set, every cull with stats writes each visited node's Classification
    // (as uint8_t) into it, kNotVisited (0xff) elsewhere. Null turns recording off. A temporal
    // culler also writes the verdicts it kept from earlier frames (frontier-aabb's kept cut
    // entries, and a repeated view's whole map), which this frame's nodesVisited does not count.
    virtual void recordVerdicts(std::vector<uint8_t>* verdicts) = 0;

protected:
    // The culler's own cull: `stats`, when given, arrives zeroed and is added to.
    virtual void cullView(const Frustum& f, VisibleSet& out, CullStats* stats) = 0;
};

// cull() with its wall time written to stats->cullMicros (when stats is given).
void timedCull(Culler& c, const Frustum& f, VisibleSet& out, CullStats* stats);

}  // namespace vfc
