#pragma once
// The leaves' boxes as six flat arrays (min x, y, z, max x, y, z), padded with NaN to a multiple
// of 64 leaves, for the flat batch culler: no hierarchy, every leaf tested against the six planes,
// one visibility bit per leaf. The no-hierarchy reference point of the scaling study.

#include "cull/wide_planes.h"
#include "vfc/scene/cull_hierarchy.h"

#include <cstdint>
#include <vector>

namespace vfc {

struct FlatBoxes {
    std::vector<float> bound[6];  // each of size paddedCount
    uint32_t count = 0;           // leaves
    uint32_t paddedCount = 0;     // a multiple of 64
    void build(const CullHierarchy& h);
};

// visible[w] bit b = leaf 64 w + b is not OUTSIDE any plane. Writes paddedCount / 64 words; the
// padding (NaN) reads as visible and is the caller's to ignore.
void flatCullScalar(const FlatBoxes& boxes, const WidePlanes& pl, uint64_t* visible);
void flatCullSse2(const FlatBoxes& boxes, const WidePlanes& pl, uint64_t* visible);
void flatCullAvx2(const FlatBoxes& boxes, const WidePlanes& pl, uint64_t* visible);  // AVX2 CPUs only

}  // namespace vfc
