#include "occlusion/pixel_owners.h"

#include <algorithm>
#include <bit>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace vfc {

void PixelOwners::bind(const SceneHierarchy& h, size_t drawItemCount) {
    if (bound_ == &h && idBegin_.size() == drawItemCount + 3) return;
    bound_ = &h;
    const uint32_t leafCount = h.bvh.leafCount();
    // Counting sort of (id, leaf) by id, ids 0..drawItemCount: the count of id at [id + 2], prefix
    // sums make [id + 1] id's start, used as its cursor while the leaves are placed in ascending
    // order, which leaves [id + 1] at id's end: id's leaves are [idBegin_[id], idBegin_[id + 1]).
    idBegin_.assign(drawItemCount + 3, 0);
    for (uint32_t k = 0; k < h.leafDrawBegin[leafCount]; ++k)
        if (h.leafDrawItems[k] < drawItemCount) ++idBegin_[size_t{h.leafDrawItems[k]} + 3];
    for (size_t i = 1; i < idBegin_.size(); ++i) idBegin_[i] += idBegin_[i - 1];
    leavesOfId_.resize(idBegin_.back());
    for (uint32_t leaf = 0; leaf < leafCount; ++leaf)
        for (uint32_t k = h.leafDrawBegin[leaf]; k < h.leafDrawBegin[leaf + 1]; ++k)
            if (h.leafDrawItems[k] < drawItemCount) leavesOfId_[idBegin_[size_t{h.leafDrawItems[k]} + 2]++] = leaf;
    owned_.assign((size_t{leafCount} + 63) / 64, 0);
}

void PixelOwners::forget() {
    bound_ = nullptr;
    idBegin_.clear();
    leavesOfId_.clear();
    owned_.clear();
}

void PixelOwners::collect(std::span<const uint32_t> ids, VisibleSet& out) {
    out.clear();
    std::fill(owned_.begin(), owned_.end(), 0);
    uint32_t last = 0;  // neighbouring pixels mostly share an owner: look each run up once
    auto mark = [&](uint32_t id) {
        if (id == last) return;
        last = id;
        if (id + size_t{2} >= idBegin_.size()) return;  // names no item (or nothing is bound)
        for (uint32_t k = idBegin_[id]; k < idBegin_[id + 1]; ++k)
            owned_[leavesOfId_[k] / 64] |= uint64_t{1} << (leavesOfId_[k] % 64);
    };
    size_t i = 0;
#if defined(__SSE2__)
    // Eight pixels at a time while they all repeat the last id (most of an image: sky, facades);
    // SSE2 is part of every amd64 CPU, so this needs no run-time dispatch.
    for (; i + 8 <= ids.size(); i += 8) {
        const __m128i repeated = _mm_set1_epi32(static_cast<int>(last));
        const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(ids.data() + i));
        const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(ids.data() + i + 4));
        const __m128i same = _mm_and_si128(_mm_cmpeq_epi32(a, repeated), _mm_cmpeq_epi32(b, repeated));
        if (_mm_movemask_epi8(same) == 0xFFFF) continue;
        for (size_t k = i; k < i + 8; ++k) mark(ids[k]);
    }
#endif
    for (; i < ids.size(); ++i) mark(ids[i]);
    for (size_t w = 0; w < owned_.size(); ++w)
        for (uint64_t bits = owned_[w]; bits != 0; bits &= bits - 1)
            out.addLeaf(static_cast<uint32_t>(w * 64 + static_cast<size_t>(std::countr_zero(bits))));
}

}  // namespace vfc
