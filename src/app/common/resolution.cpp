#include "app/common/resolution.h"

#include <charconv>

namespace vfc {
namespace {

bool parseInt(std::string_view s, int& out) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc{} && end == s.data() + s.size();
}

}  // namespace

bool parseResolution(std::string_view text, int& width, int& height) {
    const size_t x = text.find('x');
    if (x == std::string_view::npos) return false;
    int w = 0, h = 0;
    if (!parseInt(text.substr(0, x), w) || !parseInt(text.substr(x + 1), h)) return false;
    if (w < 1 || h < 1 || w > 16384 || h > 16384) return false;
    width = w;
    height = h;
    return true;
}

}  // namespace vfc
