#include "cull/culler.h"

#include <algorithm>
#include <chrono>

namespace vfc {

CullStats& CullStats::operator+=(const CullStats& o) {
    nodesVisited += o.nodesVisited;
    planeTests += o.planeTests;
    outside += o.outside;
    inside += o.inside;
    intersecting += o.intersecting;
    visibleLeaves += o.visibleLeaves;
    visibleTriangles += o.visibleTriangles;
    coherencyHits += o.coherencyHits;
    octantUses += o.octantUses;
    maskedPlanes += o.maskedPlanes;
    trEarlyOuts += o.trEarlyOuts;
    exactTests += o.exactTests;
    cullMicros += o.cullMicros;
    return *this;
}

uint64_t VisibleSet::leafCount() const {
    uint64_t n = 0;
    for (const auto& r : ranges_) n += r.end - r.begin;
    return n;
}

std::vector<uint32_t> VisibleSet::leaves() const {
    std::vector<uint32_t> out;
    out.reserve(leafCount());
    for (const auto& r : ranges_)
        for (uint32_t l = r.begin; l < r.end; ++l) out.push_back(l);
    return out;
}

bool VisibleSet::contains(uint32_t leaf) const {
    auto it = std::upper_bound(ranges_.begin(), ranges_.end(), leaf,
                               [](uint32_t v, const LeafRange& r) { return v < r.end; });
    return it != ranges_.end() && it->begin <= leaf;
}

void timedCull(Culler& c, const Frustum& f, VisibleSet& out, CullStats* stats) {
    const auto t0 = std::chrono::steady_clock::now();
    c.cull(f, out, stats);
    const auto t1 = std::chrono::steady_clock::now();
    if (stats) stats->cullMicros = std::chrono::duration<double, std::micro>(t1 - t0).count();
}

}  // namespace vfc
