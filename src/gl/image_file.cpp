#include "gl/image_file.h"

#include <sys/stat.h>

#include <cerrno>

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstring>

namespace vfc {
namespace {
void appendBytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(context);
    const auto* p = static_cast<const uint8_t*>(data);
    out->insert(out->end(), p, p + size);
}
}  // namespace

std::vector<uint8_t> encodePng(const Image& img) {
    std::vector<uint8_t> out;
    if (img.width <= 0 || img.height <= 0) return out;
    // Rendered frames are mostly flat colour: PNG filter 0 ("none") compresses them about as well
    // as stb's per-row filter search and encodes ~3x faster (measured on 1280x720 factory frames).
    // zlib level 2 instead of stb's default 8: the frames' long runs compress nearly as well, and
    // encoding no longer dominates a headless capture (pixels are unaffected).
    const int savedFilter = stbi_write_force_png_filter, savedLevel = stbi_write_png_compression_level;
    stbi_write_force_png_filter = 0;
    stbi_write_png_compression_level = 2;
    if (!stbi_write_png_to_func(appendBytes, &out, img.width, img.height, 4, img.rgba.data(), img.width * 4))
        out.clear();
    stbi_write_force_png_filter = savedFilter;
    stbi_write_png_compression_level = savedLevel;
    return out;
}

std::optional<Image> readPng(const std::string& path, std::string& error) {
    // stb opens with fopen, which waits without end on a FIFO that nothing writes to, and reads a
    // device as long as it gives bytes: only a plain file is an image.
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        const int e = errno;
        error = path + ": cannot open the image (" + std::strerror(e) + ")";
        return std::nullopt;
    }
    if (!S_ISREG(st.st_mode)) {
        error = path + ": is not a file";
        return std::nullopt;
    }
    int w = 0, h = 0, channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
    if (!data) {
        error = path + ": " + (stbi_failure_reason() ? stbi_failure_reason() : "cannot read the image");
        return std::nullopt;
    }
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.assign(data, data + static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
    stbi_image_free(data);
    return img;
}

}  // namespace vfc
