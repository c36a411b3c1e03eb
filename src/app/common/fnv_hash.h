#pragma once
// FNV-1a, 64 bit: a cheap, stable fingerprint of scene data and path files for run summaries
// (not a security hash).

#include <cstdint>
#include <span>
#include <string>

namespace vfc {

inline constexpr uint64_t kFnvOffset = 14695981039346656037ull;

[[nodiscard]] inline uint64_t fnv1a(std::span<const unsigned char> bytes, uint64_t h = kFnvOffset) {
    for (unsigned char b : bytes) {
        h ^= b;
        h *= 1099511628211ull;
    }
    return h;
}

[[nodiscard]] inline std::string hashHex(uint64_t h) {
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string s(16, '0');
    for (int i = 15; i >= 0; --i, h >>= 4) s[static_cast<size_t>(i)] = kDigits[h & 15];
    return s;
}

}  // namespace vfc
