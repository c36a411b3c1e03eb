#pragma once
// Pixel rectangles of row-major images: what a partial read-back returns, put back in place.

#include <algorithm>
#include <cstddef>

namespace vfc {

// Copies `rect`, the pixels [x0, x1] x [y0, y1] read back as tight rows (the first row first), into
// `image`, whose rows are `imageWidth` pixels long, at the same place. The rectangle must lie in
// the image.
template <class Pixel>
void copyRectInto(const Pixel* rect, int x0, int y0, int x1, int y1, Pixel* image, int imageWidth) {
    const auto rowLength = static_cast<size_t>(x1 - x0 + 1);
    for (int y = y0; y <= y1; ++y)
        std::copy_n(rect + static_cast<size_t>(y - y0) * rowLength, rowLength,
                    image + static_cast<size_t>(y) * static_cast<size_t>(imageWidth) + static_cast<size_t>(x0));
}

}  // namespace vfc
