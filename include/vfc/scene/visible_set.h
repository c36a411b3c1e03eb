#pragma once
// What a visibility stage hands to drawing: visible leaves of a CullHierarchy. It lives in the
// scene layer, below both the cullers that fill it and the renderer that draws it, so neither
// depends on the other.

#include <cstdint>
#include <vector>

namespace vfc {

// Visible leaves as sorted, disjoint half-open ranges of leaf ordinals: an INSIDE subtree costs
// one range, however many leaves it holds.
struct LeafRange {
    uint32_t begin, end;
    friend bool operator==(const LeafRange&, const LeafRange&) = default;
};

class VisibleSet {
public:
    void clear() { ranges_.clear(); }
    void addRange(uint32_t begin, uint32_t end) {
        if (!ranges_.empty() && ranges_.back().end == begin) {
            ranges_.back().end = end;
        } else {
            ranges_.push_back({begin, end});
        }
    }
    void addLeaf(uint32_t leaf) { addRange(leaf, leaf + 1); }
    // Replaces the set by [first, last): ranges that are already sorted, non-empty, disjoint and
    // not touching (what addRange would have made of them); checked in debug builds.
    void assignSortedRanges(const LeafRange* first, const LeafRange* last);
    [[nodiscard]] const std::vector<LeafRange>& ranges() const { return ranges_; }
    [[nodiscard]] uint64_t leafCount() const;
    [[nodiscard]] std::vector<uint32_t> leaves() const;  // expanded, ascending
    [[nodiscard]] bool contains(uint32_t leaf) const;    // binary search
    friend bool operator==(const VisibleSet&, const VisibleSet&) = default;

private:
    std::vector<LeafRange> ranges_;
};

// The leaves in both `a` and `b` (linear in their range counts).
[[nodiscard]] VisibleSet intersection(const VisibleSet& a, const VisibleSet& b);
// The leaves of `a` that are not in `b` (linear in their range counts).
[[nodiscard]] VisibleSet difference(const VisibleSet& a, const VisibleSet& b);

}  // namespace vfc
