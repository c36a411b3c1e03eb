#pragma once
// PNG encoding and decoding (Debian's stb_image / stb_image_write; their implementations are
// compiled once, in third_party/tinygltf_impl.cpp).

#include "gl/readback.h"

#include <optional>
#include <string>
#include <vector>

namespace vfc {

// PNG file bytes of `img` (rows top to bottom). Empty on failure.
[[nodiscard]] std::vector<uint8_t> encodePng(const Image& img);
// Reads a PNG (any channel count, converted to RGBA8). Null with `error` naming the file.
[[nodiscard]] std::optional<Image> readPng(const std::string& path, std::string& error);

}  // namespace vfc
