#pragma once
// Per-frame counters of the occlusion stage, the second stage of the visibility pipeline. Like
// CullStats they are overwritten by every Occluder::occlude call, and one column table names them
// for every report (headless and viewer --timings, the bench), so equal counts are equal text.

#include <cstdint>
#include <iterator>
#include <optional>

namespace vfc {

struct OcclusionStats {
    uint64_t nodesTested = 0;        // hierarchy nodes compared with the depth pyramid (or queried)
    uint64_t nodesOccluded = 0;      // of those, proven hidden (their subtrees are skipped)
    uint64_t texelsTested = 0;       // pyramid texels compared one by one with a box's face depths (hiz)
    uint64_t leavesRemoved = 0;      // frustum-visible leaves the stage removed
    uint64_t trianglesRemoved = 0;   // their triangles
    uint64_t occluderLeaves = 0;     // leaves drawn into the stage's own depth pass
    uint64_t occluderTriangles = 0;  // their triangles
    uint64_t occluderDrawCalls = 0;  // the depth pass's draw calls
    uint64_t pixelOwners = 0;        // leaves owning a pixel of the depth pass, kept untested (hiz)
    uint64_t queriesIssued = 0;      // hardware occlusion queries issued
    uint64_t queriesWaited = 0;      // of those, results the CPU had to wait for
    double cpuMs = 0.0;              // wall time of the occlude call (includes waiting for the GL)
    double depthPassMs = 0.0;        // of which: drawing the occluders' depth
    double pyramidMs = 0.0;          // of which: read-back and pyramid build
    double testMs = 0.0;             // of which: testing the hierarchy
};

struct OcclusionCounterColumn {
    const char* name;
    uint64_t OcclusionStats::*field;
};
inline constexpr OcclusionCounterColumn kOcclusionCounterColumns[] = {
    {"occ_nodes_tested", &OcclusionStats::nodesTested},
    {"occ_nodes_occluded", &OcclusionStats::nodesOccluded},
    {"occ_texels_tested", &OcclusionStats::texelsTested},
    {"occ_leaves_removed", &OcclusionStats::leavesRemoved},
    {"occ_triangles_removed", &OcclusionStats::trianglesRemoved},
    {"occ_occluder_leaves", &OcclusionStats::occluderLeaves},
    {"occ_occluder_triangles", &OcclusionStats::occluderTriangles},
    {"occ_occluder_draw_calls", &OcclusionStats::occluderDrawCalls},
    {"occ_pixel_owners", &OcclusionStats::pixelOwners},
    {"occ_queries_issued", &OcclusionStats::queriesIssued},
    {"occ_queries_waited", &OcclusionStats::queriesWaited},
};
// The times, by column name, in report order.
struct OcclusionTimeColumn {
    const char* name;
    double OcclusionStats::*field;
};
inline constexpr OcclusionTimeColumn kOcclusionTimeColumns[] = {
    {"occ_ms", &OcclusionStats::cpuMs},
    {"occ_depth_pass_ms", &OcclusionStats::depthPassMs},
    {"occ_pyramid_ms", &OcclusionStats::pyramidMs},
    {"occ_test_ms", &OcclusionStats::testMs},
};
static_assert(sizeof(OcclusionStats) == std::size(kOcclusionCounterColumns) * sizeof(uint64_t) +
                                            std::size(kOcclusionTimeColumns) * sizeof(double));

}  // namespace vfc
