#include "scene/gltf/glb_container.h"

#include <bit>
#include <cstring>

namespace vfc {
namespace {

static_assert(std::endian::native == std::endian::little, "GLB fields are read as little-endian");

constexpr uint32_t kMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr uint32_t kBinChunk = 0x004E4942;   // "BIN\0"
constexpr size_t kHeaderSize = 12;
constexpr size_t kChunkHeaderSize = 8;

uint32_t readU32(std::span<const uint8_t> b, size_t at) {
    uint32_t v;
    std::memcpy(&v, b.data() + at, 4);
    return v;
}

std::string chunkName(uint32_t type) {
    if (type == kJsonChunk) return "JSON";
    if (type == kBinChunk) return "BIN";
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%08x", type);
    return hex;
}

}  // namespace

bool looksLikeGlb(std::span<const uint8_t> bytes) { return bytes.size() >= 4 && readU32(bytes, 0) == kMagic; }

std::optional<std::string> checkGlbContainer(std::span<const uint8_t> bytes, std::vector<std::string>& warnings) {
    const uint64_t actual = bytes.size();
    if (actual < kHeaderSize)
        return "unexpected end of GLB header (" + std::to_string(actual) + " bytes, the header needs 12)";
    if (readU32(bytes, 0) != kMagic) return "invalid GLB magic (not a binary glTF file)";
    if (const uint32_t version = readU32(bytes, 4); version != 2)
        return "unsupported GLB version " + std::to_string(version) + " (only 2 is supported)";
    const uint64_t declared = readU32(bytes, 8);
    // Walk the chunks inside both the declared and the actual length, reporting whichever ends
    // first: a truncated file and a lying header are different problems.
    uint64_t pos = kHeaderSize;
    int chunks = 0;
    while (pos < declared && pos < actual) {
        if (actual - pos < kChunkHeaderSize) return "unexpected end of GLB chunk header at byte " + std::to_string(pos);
        const uint64_t length = readU32(bytes, pos);
        const uint32_t type = readU32(bytes, pos + 4);
        const uint64_t end = pos + kChunkHeaderSize + length;
        const std::string name = chunkName(type);
        if (chunks == 0 && type != kJsonChunk) return "first GLB chunk must be JSON, found " + name;
        if (chunks > 0 && type == kJsonChunk) return "GLB has more than one JSON chunk";
        if (type == kBinChunk && chunks != 1) return "GLB BIN chunk must directly follow the JSON chunk";
        if (end > declared)
            return "GLB " + name + " chunk (length " + std::to_string(length) + ") does not fit the declared GLB length " +
                   std::to_string(declared);
        if (end > actual)
            return "unexpected end of GLB " + name + " chunk data (needs " + std::to_string(end) + " bytes, file has " +
                   std::to_string(actual) + ")";
        if (chunks == 0 && length == 0) return "GLB JSON chunk is empty";
        if (length % 4 != 0)
            warnings.push_back("GLB " + name + " chunk length " + std::to_string(length) + " is not a multiple of 4");
        pos = end;
        ++chunks;
    }
    if (chunks == 0) return "GLB has no JSON chunk";
    if (declared != actual)
        return "declared GLB length " + std::to_string(declared) + " does not match the file size " +
               std::to_string(actual);
    return std::nullopt;
}

}  // namespace vfc
