#include "gl/readback.h"

#include "gl/gl_loader.h"

#include <algorithm>

namespace vfc {

Image readPixels(int width, int height) {
    Image img;
    img.width = width;
    img.height = height;
    img.rgba.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    const size_t row = static_cast<size_t>(width) * 4;
    for (int y = 0; y < height / 2; ++y) {
        auto* a = img.rgba.data() + static_cast<size_t>(y) * row;
        auto* b = img.rgba.data() + static_cast<size_t>(height - 1 - y) * row;
        std::swap_ranges(a, a + row, b);
    }
    return img;
}

}  // namespace vfc
