#pragma once
// What one cull call counted, and the column names every report (viewer and headless --timings,
// the bench's per-frame counters) writes them under, so their files can be compared column by
// column.

#include <cstdint>

namespace vfc {

// The counters of one cull call: one view, one frame. Culler::cull overwrites them, so a caller
// that keeps one CullStats across frames reads this frame's numbers, never a running sum; totals
// over a path are the caller's business (operator+=).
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
    uint64_t pairedPlanes = 0;    // nf: near or far verdicts read off the partner's extent (no test of their own)
    uint64_t coneRejects = 0;     // cone: OUTSIDE verdicts from the enclosing cone, before any plane
    double cullMicros = 0.0;      // wall time of the cull call, filled by timedCull()

    CullStats& operator+=(const CullStats& o);
};

// The counters of CullStats by report column name, in report order (cullMicros is a time and
// each report formats it itself).
struct CullCounterColumn {
    const char* name;
    uint64_t CullStats::*field;
};
inline constexpr CullCounterColumn kCullCounterColumns[] = {
    {"nodes_visited", &CullStats::nodesVisited},         {"plane_tests", &CullStats::planeTests},
    {"outside", &CullStats::outside},                    {"inside", &CullStats::inside},
    {"intersecting", &CullStats::intersecting},          {"visible_leaves", &CullStats::visibleLeaves},
    {"visible_triangles", &CullStats::visibleTriangles}, {"coherency_hits", &CullStats::coherencyHits},
    {"octant_uses", &CullStats::octantUses},             {"masked_planes", &CullStats::maskedPlanes},
    {"tr_early_outs", &CullStats::trEarlyOuts},          {"exact_tests", &CullStats::exactTests},
    {"paired_planes", &CullStats::pairedPlanes},         {"cone_rejects", &CullStats::coneRejects},
};

}  // namespace vfc
