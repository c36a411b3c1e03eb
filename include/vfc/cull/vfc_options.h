#pragma once
// The paper's optimizations (sections 2.1.2-2.1.5, 3.1) and the variants its section 5 proposes
// (docs/culling.md "Section 5's variants"), as independent bits. Each combination is compiled as its
// own instantiation, so an option that is off costs nothing.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace vfc {

enum VfcOption : uint32_t {
    kPlaneCoherency = 1u << 0,  // "pc": test last frame's rejecting plane first
    kOctant = 1u << 1,          // "oct": only the three outer planes of the centre's octant
    kMasking = 1u << 2,         // "mask": skip planes the parent is inside
    kTrCoherency = 1u << 3,     // "tr": reuse OUTSIDE verdicts across pure translations/rotations
    kPrecomputedNp = 1u << 4,   // "np": n/p-vertex indices precomputed per frame (AABB only)
    kNearFarPair = 1u << 5,     // "nf": near and far planes as one parallel pair, one extent for both
    kIntersectCache = 1u << 6,  // "ic": remember a straddled plane per node and test it first next frame
    kIndexOrder = 1u << 7,      // "io": planes in index order instead of Performer's
    kViewCone = 1u << 8,        // "cone": reject by the frustum's enclosing cone before the planes
};
inline constexpr uint32_t kVfcOptionCount = 9;
inline constexpr uint32_t kAllVfcOptions = (1u << kVfcOptionCount) - 1;
// The paper's five and section 5's four.
inline constexpr uint32_t kPaperVfcOptionCount = 5;
inline constexpr uint32_t kPaperVfcOptions = (1u << kPaperVfcOptionCount) - 1;
inline constexpr uint32_t kFutureVfcOptions = kAllVfcOptions & ~kPaperVfcOptions;

struct VfcOptionInfo {
    VfcOption bit;
    std::string_view key;
    std::string_view description;
};
inline constexpr VfcOptionInfo kVfcOptionInfo[kVfcOptionCount] = {
    {kPlaneCoherency, "pc", "plane-coherency test (2.1.2)"},
    {kOctant, "oct", "octant test (2.1.3), symmetric frusta only"},
    {kMasking, "mask", "masking (2.1.4)"},
    {kTrCoherency, "tr", "TR coherency (2.1.5)"},
    {kPrecomputedNp, "np", "n/p-vertex indices precomputed per frame (3.1)"},
    {kNearFarPair, "nf", "near and far planes as one parallel pair (5)"},
    {kIntersectCache, "ic", "a straddled plane cached per node, tested first next frame (5)"},
    {kIndexOrder, "io", "planes in index order, not Performer's (2.1.2)"},
    {kViewCone, "cone", "the frustum's enclosing cone as a pre-test (4, Shene)"},
};

// "pc,oct,mask", "all", "none" or "" -> bits, restricted to `allowed`. Error text names the
// offending option.
[[nodiscard]] std::optional<uint32_t> parseVfcOptions(std::string_view text, uint32_t allowed, std::string& error);
[[nodiscard]] std::string formatVfcOptions(uint32_t bits);
// A culler spec: NAME, or NAME:OPTIONS when any option bit is set.
[[nodiscard]] std::string formatCullerSpec(std::string_view name, uint32_t bits);

}  // namespace vfc
