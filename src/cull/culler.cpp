#include "cull/culler.h"

#include <algorithm>
#include <chrono>
#include <iterator>

namespace vfc {

// Every counter is in the column table; a field added to CullStats without a column fails here.
static_assert(sizeof(CullStats) == std::size(kCullCounterColumns) * sizeof(uint64_t) + sizeof(double));

CullStats& CullStats::operator+=(const CullStats& o) {
    for (const CullCounterColumn& c : kCullCounterColumns) this->*c.field += o.*c.field;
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
