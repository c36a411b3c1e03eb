#pragma once
// frontier-aabb's translation sweep (docs/culling.md "The translation sweep"). While the camera
// only translates, the six plane normals stay bit for bit what they were and only the offsets
// move. A leaf is outside plane p exactly when its box's least signed distance to the plane,
// key_p = n_p.c - |n_p|.e + d_p, taken with the offset d_p of the frame the sweep was built on,
// exceeds that offset's change since (and a rounding margin). So each plane's leaves are put in
// buckets by key once (a counting sort, linear in the leaves); a frame moves six thresholds
// through the buckets, and only the entries of the buckets a threshold passes over or stops in
// are looked at: the leaves whose verdict may have changed.
//
// Keys are computed in double against the exact planes (Frustum::exactPlanes) and kept rounded
// down to float; the comparison adds a margin for the rounding of the key and the offsets. So a
// leaf is OUTSIDE only when it is exactly outside, and it is OUTSIDE whenever it is outside by
// more than the float rounding of its key (a few ulps of its distance).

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
    uint64_t leavesCulled = 0;  // leaves that were visible and are outside now
    uint64_t rangeWords = 0;    // visibility words read to make the visible ranges again
};

class TranslationSweep {
public:
    // About this many leaves per bucket: a frame compares every entry of the bucket its
    // threshold is in.
    static constexpr uint32_t kBucketLeaves = 4;
    // Up to this many leaves changed in a frame, the visible ranges are patched (a binary search
    // and a move of the ranges after it, each); past it, made again from a bit per leaf.
    static constexpr size_t kMaxPatchedLeaves = 4;
    // Leaf ordinals share their entry's word with a flag, so a hierarchy of this many leaves or
    // more cannot be swept (sweepable()).
    static constexpr uint32_t kMaxLeaves = 1u << 31;
    [[nodiscard]] static bool sweepable(const CullHierarchy& h) { return h.leafCount() < kMaxLeaves; }
    // Half the span of the root box's signed distances along `normal`: every leaf's key lies
    // within it of the root centre's distance. `h` must have a node.
    [[nodiscard]] static double rootHalfSpan(const CullHierarchy& h, const glm::dvec3& normal);

    // Builds the six lists for `f`'s plane normals over `h`'s leaves and classifies them for `f`.
    // An empty or non-finite leaf is never outside (every culler draws one tested on its own).
    // The counts: every listed leaf's six keys compared, and the entries found outside. `h` must
    // have a node (a root).
    SweepCounts build(const CullHierarchy& h, const Frustum& f);
    void clear() { built_ = false; }  // the memory is kept for the next build
    // Volumes of the hierarchy moved: the leaves' boxes, kept from one build to the next (for one
    // hierarchy: a build for another reads its own), are read again at the next build, and the
    // lists are dropped.
    void forgetVolumes();
    [[nodiscard]] bool built() const { return built_; }
    // Whether `f` has the plane normals the lists were built for, bit for bit: then only its
    // offsets differ, and advance() gives its exact verdicts.
    [[nodiscard]] bool follows(const Frustum& f) const;
    // Moves the thresholds to `f`'s offsets (follows(f) must hold), updating the verdicts of the
    // leaves they pass.
    SweepCounts advance(const Frustum& f);
    // The leaves that are outside no plane, as sorted, disjoint, non-touching leaf ranges.
    [[nodiscard]] const std::vector<LeafRange>& visibleRanges() const { return ranges_; }
    [[nodiscard]] bool outside(uint32_t leaf) const { return outsideMask_[leaf] != 0; }
    [[nodiscard]] uint64_t outsideLeaves() const { return outsideLeaves_; }

private:
    // A leaf in one plane's list: its key, and whether it is outside that plane now (so that a
    // frame reads the leaf's mask only when the entry changes side).
    // The flag is the low bit, not the sign bit: g++ 12.2 at -O1 and above drops a sign-bit test
    // compared with another bit test (`((v >> 31) != 0) != ((m >> p) & 1)`: docs/toolchain.md).
    struct Entry {
        float key;
        uint32_t leafAndOutside;  // leaf ordinal << 1, | 1 when outside the plane
    };
    // One plane's entries in buckets of descending key, about kBucketLeaves each, in no order
    // within a bucket: every key of a bucket exceeds every key of the buckets after it.
    struct PlaneList {
        std::vector<Entry> entries;
        std::vector<uint32_t> bucketStart;  // bucketCount + 1
        double top = 0.0, invWidth = 0.0;   // bucketOf(k) = floor((top - k) * invWidth), clamped
        uint32_t lastBucket = 0;
        uint32_t bucket = 0;        // the bucket of the last threshold
        double startOffset = 0.0;   // d_p of the frame the keys were taken with
        glm::dvec3 normal{0.0};

        [[nodiscard]] uint32_t bucketOf(double k) const;
    };

    void keepBoxes(const CullHierarchy& h);
    // OUTSIDE plane p when key > threshold(p, f): the offset's change and the rounding margin.
    [[nodiscard]] double threshold(int p, const Frustum& f) const;
    // Moves plane p's threshold to `t`, updating the entries it passed over (whole buckets) and
    // those of the bucket it stops in (one by one).
    void moveThreshold(int p, double t, SweepCounts& counts);
    void setSide(Entry& e, bool outside, uint8_t bit, SweepCounts& counts);
    // A leaf whose mask went from zero to not (or back) and may have gone back again since: the
    // ranges follow its mask as it is at the end of the frame.
    void addToRanges(uint32_t leaf);
    void removeFromRanges(uint32_t leaf);
    void rebuildRanges();

    std::array<PlaneList, kPlaneCount> planes_;
    std::vector<uint8_t> outsideMask_;    // per leaf: bit p = outside plane p
    std::vector<uint64_t> visibleBits_;   // bit per leaf: its mask is zero
    std::vector<LeafRange> ranges_;       // the leaves with no bit of the mask set
    std::vector<uint32_t> flipped_;       // this frame's leaves whose mask went to or from zero
    std::vector<uint32_t> listed_;        // the leaves in the lists (not empty, finite)
    std::array<std::vector<double>, 6> box_;  // the listed leaves' centre x, y, z, extent x, y, z
    std::vector<float> keys_;                // build(): one plane's keys and buckets
    std::vector<uint32_t> bucketOfEntry_;
    std::vector<uint32_t> offsetA_, offsetB_;  // build(): the counting sort's two halves
    const CullHierarchy* boxesOf_ = nullptr;  // whose leaves box_ holds
    uint64_t outsideLeaves_ = 0;
    uint32_t leafCount_ = 0;
    double coordinateBound_ = 0.0;
    bool built_ = false;
};

}  // namespace vfc
