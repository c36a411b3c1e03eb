#include "vfc/cull/simd_level.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>

namespace vfc {
namespace {

constexpr std::pair<SimdLevel, std::string_view> kNames[] = {
    {SimdLevel::Scalar, "scalar"}, {SimdLevel::Sse2, "sse2"}, {SimdLevel::Avx2, "avx2"}};

std::optional<SimdLevel> environmentCap() {
    const char* value = std::getenv("VFC_SIMD");
    return value ? parseSimdLevel(value) : std::nullopt;
}

// 0xff: no cap.
std::atomic<uint8_t>& capStorage() {
    static std::atomic<uint8_t> cap{[] {
        const auto c = environmentCap();
        return c ? static_cast<uint8_t>(*c) : uint8_t{0xff};
    }()};
    return cap;
}

}  // namespace

std::string_view simdLevelName(SimdLevel level) {
    for (const auto& [l, name] : kNames)
        if (l == level) return name;
    return "scalar";
}

std::optional<SimdLevel> parseSimdLevel(std::string_view name) {
    for (const auto& [l, n] : kNames)
        if (n == name) return l;
    return std::nullopt;
}

SimdLevel detectedSimdLevel() {
#if defined(__x86_64__) || defined(__i386__)
    static const SimdLevel level = [] {
        __builtin_cpu_init();
        if (__builtin_cpu_supports("avx2")) return SimdLevel::Avx2;
        if (__builtin_cpu_supports("sse2")) return SimdLevel::Sse2;
        return SimdLevel::Scalar;
    }();
    return level;
#else
    return SimdLevel::Scalar;
#endif
}

SimdLevel activeSimdLevel() {
    const uint8_t cap = capStorage().load(std::memory_order_relaxed);
    return static_cast<SimdLevel>(std::min<uint8_t>(static_cast<uint8_t>(detectedSimdLevel()), cap));
}

void setSimdLevelCap(std::optional<SimdLevel> cap) {
    capStorage().store(cap ? static_cast<uint8_t>(*cap) : uint8_t{0xff}, std::memory_order_relaxed);
}

}  // namespace vfc
