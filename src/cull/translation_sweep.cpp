#include "cull/translation_sweep.h"

#include "cull/bit_runs.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace vfc {
namespace {

// Up to this many leaves changed in a frame, the visible ranges are patched (a binary search and
// a move of the ranges after it, each); past it, made again from the visibility bits.
constexpr size_t kMaxPatchedLeaves = 4;

}  // namespace

uint32_t TranslationSweep::PlaneList::bucketOf(double k) const {
    // Non-increasing in k (each step rounds monotonically), so a key in an earlier bucket than a
    // threshold's exceeds it and a key in a later one does not.
    double x = (top - k) * invWidth;
    x = x > 0.0 ? x : 0.0;  // also a NaN
    x = x < double(lastBucket) ? x : double(lastBucket);
    return static_cast<uint32_t>(x);
}

void TranslationSweep::clear() {
    // The vectors keep their memory: a sweep built again soon (the next translation) then neither
    // allocates nor faults in fresh pages.
    built_ = false;
}

void TranslationSweep::build(const CullHierarchy& h, const Frustum& f) {
    leafCount_ = h.leafCount();
    coordinateBound_ = h.coordinateBound;
    outsideMask_.assign(leafCount_, 0);
    visibleBits_.assign((leafCount_ + 63) / 64, ~uint64_t{0});
    outsideLeaves_ = 0;
    // Centre and extent in double (exact sums of the float bounds, or within an ulp of them), in
    // structure-of-arrays form for the key loops below. An empty or non-finite leaf (a negative
    // or NaN extent, or a non-finite sum) is left out of the lists, and so is never outside.
    listed_.clear();
    for (auto& v : box_) v.clear();
    for (uint32_t l = 0; l < leafCount_; ++l) {
        const Aabb& b = h.aabb[h.leafNode[l]];
        const glm::dvec3 lo(b.min), hi(b.max);
        const glm::dvec3 c = (lo + hi) * 0.5, e = (hi - lo) * 0.5;
        if (!(e.x >= 0.0 && e.y >= 0.0 && e.z >= 0.0) || !std::isfinite(c.x + c.y + c.z + e.x + e.y + e.z)) continue;
        listed_.push_back(l);
        const double values[6] = {c.x, c.y, c.z, e.x, e.y, e.z};
        for (int k = 0; k < 6; ++k) box_[k].push_back(values[k]);
    }
    const auto n = static_cast<uint32_t>(listed_.size());
    const uint32_t buckets = std::max<uint32_t>(1, n / kBucketLeaves);
    // Each plane's keys lie between the least and the largest signed distance of the root's box,
    // which holds every leaf: the buckets split that span (keys rounded past it are clamped).
    const Aabb& root = h.aabb[0];
    const glm::dvec3 rootCentre = (glm::dvec3(root.min) + glm::dvec3(root.max)) * 0.5;
    const glm::dvec3 rootExtent = (glm::dvec3(root.max) - glm::dvec3(root.min)) * 0.5;
    keys_.resize(n);
    bucketOfEntry_.resize(n);
    for (int p = 0; p < kPlaneCount; ++p) {
        PlaneList& list = planes_[p];
        const glm::dvec3 nn(f.exactPlanes[p]);
        const double w = f.exactPlanes[p].w;
        list.normal = nn;
        list.startOffset = w;
        const double mid = glm::dot(nn, rootCentre) + w;
        const double half = glm::dot(glm::abs(nn), rootExtent);
        list.top = mid + half;
        list.invWidth = half > 0.0 && std::isfinite(half) ? double(buckets) / (2.0 * half) : 0.0;
        list.lastBucket = buckets - 1;
        list.bucket = 0;
        // The keys, then their buckets: loops without a branch, which the compiler vectorizes.
        const double ax = std::fabs(nn.x), ay = std::fabs(nn.y), az = std::fabs(nn.z);
        const double *cx = box_[0].data(), *cy = box_[1].data(), *cz = box_[2].data();
        const double *ex = box_[3].data(), *ey = box_[4].data(), *ez = box_[5].data();
        double* keys = keys_.data();
        for (uint32_t i = 0; i < n; ++i)
            keys[i] = nn.x * cx[i] + nn.y * cy[i] + nn.z * cz[i] - (ax * ex[i] + ay * ey[i] + az * ez[i]) + w;
        // The counting sort: bucket sizes, their starts, and the scatter, highest keys first.
        list.bucketStart.assign(buckets + 2, 0);  // one spare slot: the scatter's offsets
        uint32_t* bucketOfEntry = bucketOfEntry_.data();
        for (uint32_t i = 0; i < n; ++i) bucketOfEntry[i] = list.bucketOf(keys[i]);
        for (uint32_t i = 0; i < n; ++i) ++list.bucketStart[bucketOfEntry[i] + 2];
        for (uint32_t b = 2; b < buckets + 2; ++b) list.bucketStart[b] += list.bucketStart[b - 1];
        list.entries.resize(n);
        for (uint32_t i = 0; i < n; ++i) list.entries[list.bucketStart[bucketOfEntry_[i] + 1]++] = {keys[i], listed_[i]};
        list.bucketStart.pop_back();  // now bucketStart[b] is bucket b's first entry, [buckets] = n
    }
    built_ = true;
    // Every entry starts inside its plane with its threshold in bucket 0: moving the thresholds
    // to the frame's marks what is outside.
    SweepCounts ignored;
    flipped_.clear();
    for (int p = 0; p < kPlaneCount; ++p) moveThreshold(p, threshold(p, f), ignored);
    rebuildRanges();
}

bool TranslationSweep::follows(const Frustum& f) const {
    if (!built_) return false;
    for (int p = 0; p < kPlaneCount; ++p)
        if (glm::dvec3(f.exactPlanes[p]) != planes_[p].normal) return false;
    return true;
}

double TranslationSweep::threshold(int p, const Frustum& f) const {
    // The least distance now is key + (d_now - d_start). Its rounding (centre and extent, three
    // products and sums each, the offsets and their difference) stays within a few units of
    // DBL_EPSILON of 4 * bound + 2 |d_start| + |d_now| (|c| and |e| are at most sqrt(3) * bound);
    // the margin is 32 such units.
    const double start = planes_[p].startOffset, now = f.exactPlanes[p].w;
    const double margin = 32.0 * DBL_EPSILON * (4.0 * coordinateBound_ + 2.0 * std::fabs(start) + std::fabs(now));
    return margin + (start - now);
}

SweepCounts TranslationSweep::advance(const Frustum& f) {
    SweepCounts counts;
    flipped_.clear();
    for (int p = 0; p < kPlaneCount; ++p) moveThreshold(p, threshold(p, f), counts);
    // A few leaves changed: the ranges are patched leaf by leaf (a binary search and a short move
    // each). Many (a jump): they are made again from the masks, in one pass.
    if (flipped_.size() > kMaxPatchedLeaves) {
        rebuildRanges();
    } else {
        for (const uint32_t leaf : flipped_) {
            if (outsideMask_[leaf] != 0) removeFromRanges(leaf);
            else addToRanges(leaf);
        }
    }
    return counts;
}

void TranslationSweep::rebuildRanges() {
    ranges_.clear();
    forEachBitRun(visibleBits_, leafCount_, [this](uint32_t begin, uint32_t end) {
        if (!ranges_.empty() && ranges_.back().end == begin) ranges_.back().end = end;
        else ranges_.push_back({begin, end});
    });
}

void TranslationSweep::moveThreshold(int p, double t, SweepCounts& counts) {
    PlaneList& list = planes_[p];
    if (list.entries.empty()) return;
    // Entries of buckets before t's exceed t and those of later ones do not: the buckets the
    // threshold passed over go to their side whole, and bucket b's entries are compared one by
    // one (a bucket holds a handful; no order within it is needed).
    const uint32_t from = list.bucket, to = list.bucketOf(t);
    const auto bit = static_cast<uint8_t>(1u << p);
    const Entry* e = list.entries.data();
    if (to > from) {  // the threshold fell: all of buckets [from, to) is outside now
        for (uint32_t i = list.bucketStart[from]; i < list.bucketStart[to]; ++i)
            if (!(outsideMask_[e[i].leaf] & bit)) markOutside(e[i].leaf, bit), ++counts.crossedOut;
        counts.compared += list.bucketStart[to] - list.bucketStart[from];
    } else if (to < from) {  // it rose: all of buckets (to, from] is inside
        for (uint32_t i = list.bucketStart[to + 1]; i < list.bucketStart[from + 1]; ++i)
            if (outsideMask_[e[i].leaf] & bit) markInside(e[i].leaf, bit), ++counts.crossedIn;
        counts.compared += list.bucketStart[from + 1] - list.bucketStart[to + 1];
    }
    list.bucket = to;
    scanBucket(p, to, t, counts);
}

void TranslationSweep::scanBucket(int p, uint32_t b, double t, SweepCounts& counts) {
    const PlaneList& list = planes_[p];
    const auto bit = static_cast<uint8_t>(1u << p);
    const Entry* e = list.entries.data();
    const uint32_t begin = list.bucketStart[b], end = list.bucketStart[b + 1];
    for (uint32_t i = begin; i < end; ++i) {
        const bool outside = e[i].key > t, was = (outsideMask_[e[i].leaf] & bit) != 0;
        if (outside == was) continue;
        if (outside) markOutside(e[i].leaf, bit), ++counts.crossedOut;
        else markInside(e[i].leaf, bit), ++counts.crossedIn;
    }
    counts.compared += end - begin;
}

void TranslationSweep::markOutside(uint32_t leaf, uint8_t bit) {
    uint8_t& mask = outsideMask_[leaf];
    if (mask == 0) {
        ++outsideLeaves_;
        visibleBits_[leaf / 64] &= ~(uint64_t{1} << (leaf % 64));
        flipped_.push_back(leaf);
    }
    mask |= bit;
}

void TranslationSweep::markInside(uint32_t leaf, uint8_t bit) {
    uint8_t& mask = outsideMask_[leaf];
    mask &= static_cast<uint8_t>(~bit);
    if (mask == 0) {
        --outsideLeaves_;
        visibleBits_[leaf / 64] |= uint64_t{1} << (leaf % 64);
        flipped_.push_back(leaf);
    }
}

void TranslationSweep::addToRanges(uint32_t leaf) {
    // The first range that ends at or after the leaf: it either ends right before the leaf
    // (extend it, and merge with the next when that starts right after), starts right after it
    // (extend it down), or lies beyond (a new range before it).
    auto it = std::lower_bound(ranges_.begin(), ranges_.end(), leaf,
                               [](const LeafRange& r, uint32_t l) { return r.end < l; });
    if (it != ranges_.end() && it->begin <= leaf && leaf < it->end) return;  // there already
    if (it != ranges_.end() && it->end == leaf) {
        it->end = leaf + 1;
        const auto next = it + 1;
        if (next != ranges_.end() && next->begin == leaf + 1) {
            it->end = next->end;
            ranges_.erase(next);
        }
    } else if (it != ranges_.end() && it->begin == leaf + 1) {
        it->begin = leaf;
    } else {
        ranges_.insert(it, LeafRange{leaf, leaf + 1});
    }
}

void TranslationSweep::removeFromRanges(uint32_t leaf) {
    // The range holding the leaf: the first that ends after it.
    const auto it = std::upper_bound(ranges_.begin(), ranges_.end(), leaf,
                                     [](uint32_t l, const LeafRange& r) { return l < r.end; });
    if (it == ranges_.end() || it->begin > leaf) return;  // not there
    if (it->begin == leaf && it->end == leaf + 1) {
        ranges_.erase(it);
    } else if (it->begin == leaf) {
        it->begin = leaf + 1;
    } else if (it->end == leaf + 1) {
        it->end = leaf;
    } else {
        const LeafRange after{leaf + 1, it->end};
        it->end = leaf;
        ranges_.insert(it + 1, after);
    }
}

}  // namespace vfc
