#pragma once
// Visibility as one bit per leaf, turned into the visible set's leaf ranges (flat-aabb's batch,
// frontier-aabb's translation sweep).

#include "vfc/scene/visible_set.h"

#include <bit>
#include <cstdint>
#include <vector>

namespace vfc {

// Calls emit(begin, end) for each run of set bits of `words` (bit i = leaf i, leaves below
// `count`) within a word, in order: a run across words comes in pieces that touch.
template <class Emit>
void forEachBitRun(const std::vector<uint64_t>& words, uint32_t count, Emit&& emit) {
    for (uint32_t w = 0; w < words.size(); ++w) {
        uint64_t bits = words[w];
        const uint32_t base = w * 64;
        if (count - base < 64) bits &= (uint64_t{1} << (count - base)) - 1;
        while (bits) {
            const int start = std::countr_zero(bits);
            const int run = std::countr_one(bits >> start);
            emit(base + start, base + start + run);
            if (start + run == 64) break;
            bits &= ~uint64_t{0} << (start + run);
        }
    }
}

// Appends the runs of set bits of `words` to `out` as leaf ranges.
inline void appendBitRuns(const std::vector<uint64_t>& words, uint32_t count, VisibleSet& out) {
    forEachBitRun(words, count, [&out](uint32_t begin, uint32_t end) { out.addRange(begin, end); });
}

}  // namespace vfc
