#pragma once
// frontier-aabb's cut (frontier_aabb_culler.cpp, docs/culling.md "The temporal frontier"): what
// one cut entry holds, how a frame's entries become visible leaf ranges, what one node test
// returns, and the float rounding the entries' cached bounds are kept with.

#include "vfc/math/exact_classify.h"
#include "vfc/scene/visible_set.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace vfc::frontier {

enum class CutVerdict : uint8_t { Outside, Inside, Drawn };

constexpr uint32_t kNoLeaf = 0xffffffffu;

struct CutEntry {
    uint32_t node;
    uint32_t leafBegin, leafEnd;
    uint32_t epoch;  // 0: never trusted (a rebuild's root)
    // Outside: distance outside `plane`, less that plane's offset when cached (TR coherency's
    // normalization). Inside/Drawn: the least margin over the planes, raw.
    float value;
    // The translation check, branch-free for every verdict: key > bound[keyBound] and
    // straddle > bound[plane]. Outside: key = value, keyBound = plane, straddle = +inf. Inside:
    // key = value + progress (rounded down), keyBound = kPlaneCount (the margin's bound),
    // straddle = +inf. Drawn: the same key, and straddle = how far the box sticks out of `plane`,
    // normalized like an Outside value.
    float key;
    float straddle;
    float progress;  // the epoch's travelled path or turned angle when cached, rounded down
    float reach;     // an upper bound of the box's distance from the eye; < 0: not yet known
    CutVerdict verdict;
    uint8_t plane;
    uint8_t keyBound;
    bool lastChild;  // the node is its parent's last child: only then can it complete a group
    bool empty;      // an empty leaf: drawn alone (never culled), but no obstacle to coarsening
};

// Collects this frame's visible leaf ranges in entry (so leaf) order without a branch on the
// verdict: an entry's range (empty when OUTSIDE) either extends the open range or starts a new
// one. The open range stays in registers; `buffer` needs a slot per entry plus two.
struct RangeEmitter {
    LeafRange* buffer;
    size_t count = 0;
    uint32_t openBegin = kNoLeaf, openEnd = kNoLeaf;  // slot 0 receives this sentinel

    void emit(uint32_t begin, uint32_t end) {
        const bool extends = openEnd == begin;
        const bool starts = !extends & (begin != end);
        buffer[count] = {openBegin, openEnd};  // the open range, kept only when a new one starts
        count += starts;
        openBegin = starts ? begin : openBegin;
        openEnd = (starts | extends) ? end : openEnd;
    }
    // The ranges, from slot 1 (slot 0 is the sentinel; count is 0 when nothing was visible).
    std::pair<const LeafRange*, const LeafRange*> finish() {
        buffer[count] = {openBegin, openEnd};
        count += openBegin != kNoLeaf;
        return {buffer + 1, buffer + std::max<size_t>(count, 1)};
    }
};

// One node's test (CenterExtentTest): simd-aabb's verdict, and per plane lo = s + d - r and
// hi = s + d + r for the cached distances and margins.
struct NodeTest {
    Classification verdict;
    int outsidePlane;  // the first plane the node is OUTSIDE of
    float lo[8], hi[8];
};

// `x` in float, rounded toward minus (plus) infinity. The neighbouring float is found on the
// bits (std::nextafter is a library call, and this runs per entry and per frame).
inline float adjacentFloat(float f, bool up) {
    if (!std::isfinite(f)) return f;
    if (f == 0.0f) return up ? std::numeric_limits<float>::denorm_min() : -std::numeric_limits<float>::denorm_min();
    const uint32_t bits = std::bit_cast<uint32_t>(f);
    return std::bit_cast<float>(up == (f > 0.0f) ? bits + 1 : bits - 1);
}
inline float roundedDown(double x) {
    const float f = static_cast<float>(x);
    return static_cast<double>(f) > x ? adjacentFloat(f, false) : f;
}
inline float roundedUp(double x) {
    const float f = static_cast<float>(x);
    return static_cast<double>(f) < x ? adjacentFloat(f, true) : f;
}

}  // namespace vfc::frontier
