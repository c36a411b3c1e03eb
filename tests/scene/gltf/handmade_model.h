#pragma once
// A small glTF model the tests write themselves: two meshes placed by a matrix node and a TRS
// node, a sparse accessor, a non-indexed primitive and a line primitive, its buffer embedded
// (data URI), external or in a .glb. The hand-made tests check its exact import; the generated
// corpus damages it one way per error class.

#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <string>
#include <vector>

namespace vfc::test {

[[nodiscard]] std::string base64(const std::vector<uint8_t>& data);

template <typename T>
void put(std::vector<uint8_t>& buf, std::initializer_list<T> values) {
    for (T v : values) {
        uint8_t bytes[sizeof(T)];
        std::memcpy(bytes, &v, sizeof(T));
        buf.insert(buf.end(), bytes, bytes + sizeof(T));
    }
}

// The model's 120-byte buffer. Layout: 0 positions (36) | 36 u16 indices (6 + 2 pad) | 44 sparse
// index u8 (1 + 3 pad) | 48 sparse value (12) | 60 non-indexed positions (36) | 96 line positions (24).
[[nodiscard]] std::vector<uint8_t> bufferBytes();
// The model's JSON with buffer 0 at `bufferUri` (none: the .glb's BIN chunk).
[[nodiscard]] std::string modelJson(const std::string& bufferUri);
// The JSON with the buffer embedded as a base64 data URI.
[[nodiscard]] std::string embeddedModelJson();
// The embedded model with a base-colour texture on its first mesh, the image at `imageUri`.
[[nodiscard]] std::string texturedModelJson(const std::string& imageUri);
// A .glb of `json` (padded with spaces) and `bin` (padded with zeros; no BIN chunk when empty).
[[nodiscard]] std::vector<uint8_t> glbOf(std::string json, std::vector<uint8_t> bin);
// The model as a .glb.
[[nodiscard]] std::vector<uint8_t> glbBytes();
// A 2x2 RGBA PNG (red, green / blue, white), 75 bytes.
[[nodiscard]] std::string tinyPng();

}  // namespace vfc::test
