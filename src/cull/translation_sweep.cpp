#include "cull/translation_sweep.h"

#include "cull/bit_runs.h"
#include "vfc/math/bounds.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace vfc {
namespace {

// A float no larger than `x` and at most two of its ulps below: x less one float ulp of |x| (and the
// least denormal, for x near zero) rounded to nearest, and no more than FLT_MAX (a distance past it
// would round up to infinity). Branch-free, so the key loop vectorizes.
float floatBelow(double x) {
    return static_cast<float>(std::min(x - (std::fabs(x) * double(FLT_EPSILON) + double(FLT_TRUE_MIN)), double(FLT_MAX)));
}

}  // namespace

uint32_t TranslationSweep::PlaneList::bucketOf(double k) const {
    // Non-increasing in k (each step rounds monotonically), so a key in an earlier bucket than a
    // threshold's exceeds it and a key in a later one does not.
    double x = (top - k) * invWidth;
    x = x > 0.0 ? x : 0.0;  // also a NaN
    x = x < double(lastBucket) ? x : double(lastBucket);
    return static_cast<uint32_t>(x);
}

double TranslationSweep::rootHalfSpan(const CullHierarchy& h, const glm::dvec3& normal) {
    const Aabb& root = h.aabb[0];
    return glm::dot(glm::abs(normal), (glm::dvec3(root.max) - glm::dvec3(root.min)) * 0.5);
}

void TranslationSweep::keepBoxes(const CullHierarchy& h) {
    // An empty or non-finite leaf is left out of the lists, and so is never outside.
    listed_.clear();
    for (auto& v : box_) v.clear();
    for (uint32_t l = 0; l < h.leafCount(); ++l) {
        const Aabb& b = h.aabb[h.leafNode[l]];
        if (b.empty() || !isFinite(b)) continue;
        // Centre and extent in double: exact sums of the float bounds, or within an ulp of them.
        const glm::dvec3 lo(b.min), hi(b.max);
        const glm::dvec3 c = (lo + hi) * 0.5, e = (hi - lo) * 0.5;
        listed_.push_back(l);
        const double values[6] = {c.x, c.y, c.z, e.x, e.y, e.z};
        for (int k = 0; k < 6; ++k) box_[k].push_back(values[k]);
    }
    boxesOf_ = &h;
}

void TranslationSweep::forgetVolumes() {
    built_ = false;
    boxesOf_ = nullptr;
}

SweepCounts TranslationSweep::build(const CullHierarchy& h, const Frustum& f) {
    leafCount_ = h.leafCount();
    coordinateBound_ = h.coordinateBound;
    outsideMask_.assign(leafCount_, 0);
    visibleBits_.assign((leafCount_ + 63) / 64, ~uint64_t{0});
    outsideLeaves_ = 0;
    if (boxesOf_ != &h) keepBoxes(h);
    const auto n = static_cast<uint32_t>(listed_.size());
    const uint32_t buckets = std::max<uint32_t>(1, n / kBucketLeaves);
    // Each plane's keys lie between the least and the largest signed distance of the root's box,
    // which holds every leaf: the buckets split that span (keys rounded past it are clamped).
    const Aabb& root = h.aabb[0];
    const glm::dvec3 rootCentre = (glm::dvec3(root.min) + glm::dvec3(root.max)) * 0.5;
    keys_.resize(n);
    bucketOfEntry_.resize(n);
    for (int p = 0; p < kPlaneCount; ++p) {
        PlaneList& list = planes_[p];
        const glm::dvec3 nn(f.exactPlanes[p]);
        const double w = f.exactPlanes[p].w;
        list.normal = nn;
        list.startOffset = w;
        const double mid = glm::dot(nn, rootCentre) + w;
        const double half = rootHalfSpan(h, nn);
        list.top = mid + half;
        list.invWidth = half > 0.0 && std::isfinite(half) ? double(buckets) / (2.0 * half) : 0.0;
        list.lastBucket = buckets - 1;
        list.bucket = 0;
        // The keys in double, kept as a float below them: a loop without a branch, which the
        // compiler vectorizes. Then their buckets, from the float keys the frames compare.
        const double ax = std::fabs(nn.x), ay = std::fabs(nn.y), az = std::fabs(nn.z);
        const double *cx = box_[0].data(), *cy = box_[1].data(), *cz = box_[2].data();
        const double *ex = box_[3].data(), *ey = box_[4].data(), *ez = box_[5].data();
        float* keys = keys_.data();
        for (uint32_t i = 0; i < n; ++i)
            keys[i] = floatBelow(nn.x * cx[i] + nn.y * cy[i] + nn.z * cz[i] - (ax * ex[i] + ay * ey[i] + az * ez[i]) + w);
        uint32_t* bucketOfEntry = bucketOfEntry_.data();
        for (uint32_t i = 0; i < n; ++i) bucketOfEntry[i] = list.bucketOf(keys[i]);
        // The counting sort: bucket sizes, their starts, and the scatter, highest keys first. Two
        // halves of the leaves are counted and scattered side by side, each with offsets of its
        // own: neighbouring leaves mostly fall in one bucket, and a single running offset per
        // bucket made every step wait for the last one's store.
        const uint32_t halfway = n / 2;
        offsetA_.assign(buckets, 0);
        offsetB_.assign(buckets, 0);
        for (uint32_t i = 0; i < halfway; ++i) {
            ++offsetA_[bucketOfEntry[i]];
            ++offsetB_[bucketOfEntry[halfway + i]];
        }
        for (uint32_t i = 2 * halfway; i < n; ++i) ++offsetB_[bucketOfEntry[i]];
        list.bucketStart.resize(buckets + 1);
        uint32_t at = 0;
        for (uint32_t b = 0; b < buckets; ++b) {
            list.bucketStart[b] = at;
            const uint32_t countA = offsetA_[b];
            offsetA_[b] = at;
            at += countA;
            const uint32_t countB = offsetB_[b];
            offsetB_[b] = at;
            at += countB;
        }
        list.bucketStart[buckets] = n;
        list.entries.resize(n);
        Entry* entries = list.entries.data();
        const uint32_t* leaves = listed_.data();
        for (uint32_t i = 0; i < halfway; ++i) {
            entries[offsetA_[bucketOfEntry[i]]++] = {keys[i], leaves[i] << 1};
            entries[offsetB_[bucketOfEntry[halfway + i]]++] = {keys[halfway + i], leaves[halfway + i] << 1};
        }
        for (uint32_t i = 2 * halfway; i < n; ++i) entries[offsetB_[bucketOfEntry[i]]++] = {keys[i], leaves[i] << 1};
    }
    built_ = true;
    // Every entry starts inside its plane with its threshold in bucket 0: moving the thresholds
    // to the frame marks what is outside.
    SweepCounts counts;
    flipped_.clear();
    for (int p = 0; p < kPlaneCount; ++p) moveThreshold(p, threshold(p, f), counts);
    rebuildRanges();
    counts.compared = uint64_t{n} * kPlaneCount;
    return counts;
}

bool TranslationSweep::follows(const Frustum& f) const {
    if (!built_) return false;
    for (int p = 0; p < kPlaneCount; ++p)
        if (glm::dvec3(f.exactPlanes[p]) != planes_[p].normal) return false;
    return true;
}

double TranslationSweep::threshold(int p, const Frustum& f) const {
    // The least distance now is key + (d_now - d_start), the key taken before its rounding down
    // (which only makes the float key smaller, so never wrongly above the threshold). The double
    // rounding of the centre and extent, three products and sums each, the offsets and their
    // difference, and the exact reference's own rounding of the same distance stay within about
    // 9 units of DBL_EPSILON of bound and 3 of |d_start| and of |d_now| (|c| and |e| are at most
    // sqrt(3) * bound); the margin is 32 units of 4 * bound + 2 |d_start| + |d_now|.
    const double start = planes_[p].startOffset, now = f.exactPlanes[p].w;
    const double margin = 32.0 * DBL_EPSILON * (4.0 * coordinateBound_ + 2.0 * std::fabs(start) + std::fabs(now));
    return margin + (start - now);
}

SweepCounts TranslationSweep::advance(const Frustum& f) {
    SweepCounts counts;
    flipped_.clear();
    for (int p = 0; p < kPlaneCount; ++p) moveThreshold(p, threshold(p, f), counts);
    // A few leaves changed: the ranges are patched leaf by leaf (a binary search and a short move
    // each). Many (a jump): they are made again from the visibility bits, in one pass.
    if (flipped_.size() > kMaxPatchedLeaves) {
        rebuildRanges();
        counts.rangeWords = visibleBits_.size();
    } else {
        for (const uint32_t leaf : flipped_) {
            if (outsideMask_[leaf] != 0) removeFromRanges(leaf);
            else addToRanges(leaf);
        }
    }
    return counts;
}

void TranslationSweep::moveThreshold(int p, double t, SweepCounts& counts) {
    PlaneList& list = planes_[p];
    if (list.entries.empty()) return;
    // Entries of buckets before t's exceed t and those of later ones do not: the buckets the
    // threshold passed over go to their side whole, and the entries of the bucket it is in now
    // are compared one by one (a handful; no order within a bucket is needed).
    const uint32_t from = list.bucket, to = list.bucketOf(t);
    const auto bit = static_cast<uint8_t>(1u << p);
    Entry* e = list.entries.data();
    uint32_t begin = list.bucketStart[to], end = list.bucketStart[to + 1];
    if (to > from) {  // the threshold fell: all of buckets [from, to) is outside now
        begin = list.bucketStart[from];
    } else if (to < from) {  // it rose: all of buckets (to, from] is inside
        for (uint32_t i = end; i < list.bucketStart[from + 1]; ++i) setSide(e[i], false, bit, counts);
        counts.compared += list.bucketStart[from + 1] - end;
    }
    const uint32_t whole = list.bucketStart[to];
    for (uint32_t i = begin; i < whole; ++i) setSide(e[i], true, bit, counts);
    for (uint32_t i = whole; i < end; ++i) setSide(e[i], double(e[i].key) > t, bit, counts);
    counts.compared += end - begin;
    list.bucket = to;
}

void TranslationSweep::setSide(Entry& e, bool outside, uint8_t bit, SweepCounts& counts) {
    if ((e.leafAndOutside & 1u) == uint32_t(outside)) return;
    e.leafAndOutside ^= 1u;
    const uint32_t leaf = e.leafAndOutside >> 1;
    uint8_t& mask = outsideMask_[leaf];
    const bool wasVisible = mask == 0;
    if (outside) {
        mask |= bit;
        ++counts.crossedOut;
    } else {
        mask &= static_cast<uint8_t>(~bit);
        ++counts.crossedIn;
    }
    if (wasVisible == (mask == 0)) return;
    outsideLeaves_ += wasVisible ? 1 : -1;
    counts.leavesCulled += wasVisible;
    visibleBits_[leaf / 64] ^= uint64_t{1} << (leaf % 64);
    flipped_.push_back(leaf);
}

void TranslationSweep::rebuildRanges() {
    ranges_.clear();
    forEachBitRun(visibleBits_, leafCount_, [this](uint32_t begin, uint32_t end) {
        if (!ranges_.empty() && ranges_.back().end == begin) ranges_.back().end = end;
        else ranges_.push_back({begin, end});
    });
}

void TranslationSweep::addToRanges(uint32_t leaf) {
    // The first range that ends at or after the leaf: it either holds it already, ends right
    // before it (extend it, and merge with the next when that starts right after), starts right
    // after it (extend it down), or lies beyond (a new range before it).
    auto it = std::lower_bound(ranges_.begin(), ranges_.end(), leaf,
                               [](const LeafRange& r, uint32_t l) { return r.end < l; });
    if (it != ranges_.end() && it->begin <= leaf && leaf < it->end) return;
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
    // The range holding the leaf, if any: the first that ends after it.
    const auto it = std::upper_bound(ranges_.begin(), ranges_.end(), leaf,
                                     [](uint32_t l, const LeafRange& r) { return l < r.end; });
    if (it == ranges_.end() || it->begin > leaf) return;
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
