#pragma once
// frontier-aabb's translation sweep (docs/culling.md "The translation sweep"). While the camera
// only translates, the six plane normals stay bit for bit what they were and only the offsets
// move. A leaf is outside plane p exactly when its box's least signed distance to the plane,
// key_p = n_p.c - |n_p|.e + d_p, taken with the offset d_p of the frame the sweep was built on,
// exceeds that offset's change since (and a rounding margin). So each plane's leaves are sorted by
// key once; a frame moves six thresholds along those lists, and the leaves it steps over are the
// only ones whose verdict can have changed. Nothing else is looked at.
//
// The lists are bucketed when built (a counting sort: linear in the leaves) and a bucket is sorted
// only when a threshold first comes to lie in it, since the offsets of a walk reach few of them.
// Verdicts are computed in double against the exact planes (Frustum::exactPlanes), with a margin
// that covers the rounding of the key and the offsets: OUTSIDE only when exactly outside.

#include "vfc/math/frustum.h"
#include "vfc/scene/cull_hierarchy.h"
#include "vfc/scene/visible_set.h"  // LeafRange

#include <array>
#include <cstdint>
#include <vector>

namespace vfc {

// What one frame's advance() looked at.
struct SweepCounts {
    uint64_t compared = 0;    // list entries whose key was compared with a threshold
    uint64_t crossedOut = 0;  // (leaf, plane) pairs that went outside their plane
    uint64_t crossedIn = 0;   // and that came back inside it
};

class TranslationSweep {
public:
    // About this many leaves per bucket: a frame compares every entry of the bucket its
    // threshold is in.
    static constexpr uint32_t kBucketLeaves = 4;

    // Builds the six lists for `f`'s plane normals over `h`'s leaves and classifies them for `f`.
    // An empty or non-finite leaf is never outside (every culler draws one tested on its own).
    void build(const CullHierarchy& h, const Frustum& f);
    void clear();
    [[nodiscard]] bool built() const { return built_; }
    // Whether `f` has the plane normals the lists were built for, bit for bit: then only its
    // offsets differ, and advance() gives its exact verdicts.
    [[nodiscard]] bool follows(const Frustum& f) const;
    // Moves the thresholds to `f`'s offsets (follows(f) must hold), updating the verdicts of the
    // leaves they step over.
    SweepCounts advance(const Frustum& f);
    // The leaves that are outside no plane, as sorted, disjoint, non-touching leaf ranges.
    [[nodiscard]] const std::vector<LeafRange>& visibleRanges() const { return ranges_; }
    [[nodiscard]] bool outside(uint32_t leaf) const { return outsideMask_[leaf] != 0; }
    [[nodiscard]] uint64_t outsideLeaves() const { return outsideLeaves_; }

private:
    // One plane's leaves in buckets of descending key, about kBucketLeaves each, in no order
    // within a bucket: every key of a bucket exceeds every key of the buckets after it.
    struct Entry {
        double key;
        uint32_t leaf;
    };
    struct PlaneList {
        std::vector<Entry> entries;
        std::vector<uint32_t> bucketStart;  // bucketCount + 1
        double top = 0.0, invWidth = 0.0;  // bucketOf(k) = floor((top - k) * invWidth), clamped
        uint32_t lastBucket = 0;
        uint32_t bucket = 0;  // the bucket of the last threshold
        double startOffset = 0.0;  // d_p of the frame the keys were taken with
        glm::dvec3 normal{0.0};

        [[nodiscard]] uint32_t bucketOf(double k) const;
    };

    // OUTSIDE plane p when key > threshold(p, f): the offset's change and the rounding margin.
    [[nodiscard]] double threshold(int p, const Frustum& f) const;
    // Moves plane p's threshold to `t`, updating the verdicts of the entries it passed over and
    // of the entries in its bucket.
    void moveThreshold(int p, double t, SweepCounts& counts);
    void scanBucket(int p, uint32_t b, double t, SweepCounts& counts);
    void markOutside(uint32_t leaf, uint8_t bit);
    void markInside(uint32_t leaf, uint8_t bit);
    // A leaf whose mask went from zero to not (or back) and may have gone back again since: the
    // ranges follow its mask as it is at the end of the frame.
    void addToRanges(uint32_t leaf);
    void removeFromRanges(uint32_t leaf);
    void rebuildRanges();

    std::array<PlaneList, kPlaneCount> planes_;
    std::vector<uint8_t> outsideMask_;  // per leaf: bit p = outside plane p
    std::vector<LeafRange> ranges_;     // the leaves with no bit of the mask set
    std::vector<uint32_t> flipped_;     // this frame's leaves whose mask went to or from zero
    std::vector<uint32_t> listed_;      // the leaves in the lists (not empty, finite)
    std::vector<uint64_t> visibleBits_;  // bit per leaf: its mask is zero
    std::array<std::vector<double>, 6> box_;  // build(): listed leaves' centre x, y, z, extent x, y, z
    std::vector<double> keys_;                // build(): one plane's keys and buckets
    std::vector<uint32_t> bucketOfEntry_;
    uint64_t outsideLeaves_ = 0;
    uint32_t leafCount_ = 0;
    double coordinateBound_ = 0.0;
    bool built_ = false;
};

}  // namespace vfc
