#pragma once
// The swappable culler: one virtual call per view per frame, a hierarchy in, a visible set out.
// Never a virtual call per node (architecture.md). A culler owns its per-scene state (hot data
// laid out for its test, temporal caches); bind() builds it, invalidate() drops the caches.

#include "math/frustum.h"
#include "scene/cull_hierarchy.h"

#include <cstdint>
#include <string>
#include <vector>

namespace vfc {

// Per-frame counters (culling.md, "What the statistics must show").
struct CullStats {
    uint64_t nodesVisited = 0;    // nodes whose volume was looked at
    uint64_t planeTests = 0;      // BV-plane tests (or clip-space corner sets for clip-aabb)
    uint64_t outside = 0;         // verdicts per visited node
    uint64_t inside = 0;
    uint64_t intersecting = 0;
    uint64_t visibleLeaves = 0;
    uint64_t visibleTriangles = 0;
    uint64_t coherencyHits = 0;   // plane-coherency: the cached plane rejected the node again
    uint64_t octantUses = 0;      // nodes classified by three octant planes only
    uint64_t maskedPlanes = 0;    // plane tests skipped because the parent was inside that plane
    uint64_t trEarlyOuts = 0;     // OUTSIDE verdicts from TR coherency without a plane test
    uint64_t exactTests = 0;      // exact-sphere: corner/edge distance computations
    double cullMicros = 0.0;      // wall time of the cull call, filled by timedCull()

    CullStats& operator+=(const CullStats& o);
};

// Visible leaves as sorted, disjoint half-open ranges of leaf ordinals: an INSIDE subtree costs
// one range, however many leaves it holds.
struct LeafRange {
    uint32_t begin, end;
    friend bool operator==(const LeafRange&, const LeafRange&) = default;
};

class VisibleSet {
public:
    void clear() { ranges_.clear(); }
    void addRange(uint32_t begin, uint32_t end) {
        if (!ranges_.empty() && ranges_.back().end == begin) {
            ranges_.back().end = end;
        } else {
            ranges_.push_back({begin, end});
        }
    }
    void addLeaf(uint32_t leaf) { addRange(leaf, leaf + 1); }
    [[nodiscard]] const std::vector<LeafRange>& ranges() const { return ranges_; }
    [[nodiscard]] uint64_t leafCount() const;
    [[nodiscard]] std::vector<uint32_t> leaves() const;  // expanded, ascending
    [[nodiscard]] bool contains(uint32_t leaf) const;    // binary search
    friend bool operator==(const VisibleSet&, const VisibleSet&) = default;

private:
    std::vector<LeafRange> ranges_;
};

class Culler {
public:
    virtual ~Culler() = default;
    // Builds the per-scene state for `h`, which must outlive the culler's use of it. Drops every
    // temporal cache.
    virtual void bind(const CullHierarchy& h) = 0;
    // Culls one view. `f` must have been made with a coordinateBound >= h.coordinateBound.
    // `stats` may be null: the culler then runs its non-counting instantiation (for timing).
    virtual void cull(const Frustum& f, VisibleSet& out, CullStats* stats) = 0;
    // Drops temporal caches (TR coherency, plane coherency): call when objects moved.
    virtual void invalidate() = 0;
    // "vfc-aabb:pc,oct" style: the registry name plus the enabled options.
    [[nodiscard]] virtual std::string spec() const = 0;
    // When `verdicts` is set, every cull with stats writes each visited node's Classification
    // (as uint8_t) into it, kNotVisited (0xff) elsewhere. Null turns recording off.
    virtual void recordVerdicts(std::vector<uint8_t>* verdicts) = 0;
};

// cull() with its wall time written to stats->cullMicros (when stats is given).
void timedCull(Culler& c, const Frustum& f, VisibleSet& out, CullStats* stats);

}  // namespace vfc
