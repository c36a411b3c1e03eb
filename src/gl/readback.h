#pragma once
// Reading the current read framebuffer back to memory.

#include <cstdint>
#include <vector>

namespace vfc {

// An RGBA8 image, rows top to bottom (the order image files use).
struct Image {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // width * height * 4
};

// Reads `width` x `height` pixels from the bound read framebuffer and flips them so row 0 is the
// top (GL's row 0 is the bottom). Waits for rendering to finish.
[[nodiscard]] Image readPixels(int width, int height);

}  // namespace vfc
