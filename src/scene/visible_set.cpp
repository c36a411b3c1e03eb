#include "vfc/scene/visible_set.h"

#include <algorithm>
#include <cassert>

namespace vfc {

void VisibleSet::assignSortedRanges(const LeafRange* first, const LeafRange* last) {
    ranges_.assign(first, last);
#ifndef NDEBUG
    for (size_t i = 0; i < ranges_.size(); ++i) {
        assert(ranges_[i].begin < ranges_[i].end);
        assert(i == 0 || ranges_[i - 1].end < ranges_[i].begin);
    }
#endif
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

VisibleSet intersection(const VisibleSet& a, const VisibleSet& b) {
    VisibleSet out;
    const auto& ra = a.ranges();
    const auto& rb = b.ranges();
    size_t i = 0, j = 0;
    while (i < ra.size() && j < rb.size()) {
        const uint32_t begin = std::max(ra[i].begin, rb[j].begin), end = std::min(ra[i].end, rb[j].end);
        if (begin < end) out.addRange(begin, end);
        // The range that ends first can meet nothing further on.
        if (ra[i].end < rb[j].end) ++i;
        else ++j;
    }
    return out;
}

VisibleSet difference(const VisibleSet& a, const VisibleSet& b) {
    VisibleSet out;
    const auto& rb = b.ranges();
    size_t j = 0;  // the first range of b that may still meet a's current range
    for (const LeafRange& r : a.ranges()) {
        while (j < rb.size() && rb[j].end <= r.begin) ++j;
        uint32_t begin = r.begin;  // what of r is not yet written or removed
        for (size_t k = j; k < rb.size() && rb[k].begin < r.end; ++k) {
            if (rb[k].begin > begin) out.addRange(begin, rb[k].begin);
            begin = std::max(begin, rb[k].end);
        }
        if (begin < r.end) out.addRange(begin, r.end);
    }
    return out;
}

}  // namespace vfc
