#pragma once
// Comparing a captured frame with a baseline image (f3d-style --reference).

#include "gl/readback.h"

#include <cstdint>

namespace vfc {

struct ImageDiff {
    bool sameSize = false;
    uint64_t differing = 0;  // pixels with a channel differing by more than the tolerance
    uint64_t total = 0;
    int maxChannelDelta = 0;
    [[nodiscard]] double fraction() const { return total ? static_cast<double>(differing) / static_cast<double>(total) : 1.0; }
};

[[nodiscard]] ImageDiff compareImages(const Image& actual, const Image& expected, int tolerance);

// A picture of the difference: differing pixels in red (brighter for larger deltas) over a dimmed
// grey copy of `actual`. Same size as `actual`; `expected` may differ in size (then all red).
[[nodiscard]] Image diffImage(const Image& actual, const Image& expected, int tolerance);

}  // namespace vfc
