#include "vfc/cull/culler.h"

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

void timedCull(Culler& c, const Frustum& f, VisibleSet& out, CullStats* stats) {
    const auto t0 = std::chrono::steady_clock::now();
    c.cull(f, out, stats);
    const auto t1 = std::chrono::steady_clock::now();
    if (stats) stats->cullMicros = std::chrono::duration<double, std::micro>(t1 - t0).count();
}

}  // namespace vfc
