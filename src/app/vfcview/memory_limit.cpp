#include "app/vfcview/memory_limit.h"

#include <sys/resource.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>

namespace vfc {
namespace {

constexpr std::string_view kOption = "--max-memory";
constexpr uint64_t kMinimum = uint64_t(16) << 20;
uint64_t applied = 0;

std::string badSize(std::string_view value) {
    return std::string(kOption) + " must be a size such as 512M or 4G (at least 16M), not '" + std::string(value) + "'";
}

}  // namespace

std::optional<uint64_t> parseByteSize(std::string_view text) {
    if (text.empty()) return std::nullopt;
    int shift = 0;
    switch (text.back()) {
        case 'K': case 'k': shift = 10; break;
        case 'M': case 'm': shift = 20; break;
        case 'G': case 'g': shift = 30; break;
        case 'T': case 't': shift = 40; break;
        default: break;
    }
    if (shift) text.remove_suffix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value) || value < 0.0)
        return std::nullopt;
    const double bytes = std::ldexp(value, shift);
    if (bytes < double(kMinimum) || bytes >= 0x1p63) return std::nullopt;
    return static_cast<uint64_t>(bytes);
}

std::optional<std::string> takeMemoryLimit(std::vector<std::string_view>& args) {
    std::optional<uint64_t> limit;
    std::vector<std::string_view> rest;
    bool options = true;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string_view a = args[i];
        if (a == "--") options = false;
        std::string_view value;
        if (options && a == kOption) {
            if (i + 1 == args.size()) return std::string(kOption) + " needs a value";
            value = args[++i];
        } else if (options && a.starts_with(std::string(kOption) + "=")) {
            value = a.substr(kOption.size() + 1);
        } else {
            rest.push_back(a);
            continue;
        }
        // Given once, as every option that takes one value (command_parser.h).
        if (limit) return std::string(kOption) + " is given twice; it takes one value";
        limit = parseByteSize(value);
        if (!limit) return badSize(value);
    }
    args = std::move(rest);
    if (!limit) return std::nullopt;
    const rlimit r{static_cast<rlim_t>(*limit), static_cast<rlim_t>(*limit)};
    if (setrlimit(RLIMIT_DATA, &r) != 0)
        return std::string(kOption) + ": the system refuses the limit (" + std::strerror(errno) + ")";
    applied = *limit;
    return std::nullopt;
}

uint64_t memoryLimit() { return applied; }

}  // namespace vfc
