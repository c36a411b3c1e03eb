#include "app/common/output_template.h"

#include <charconv>

namespace vfc {
namespace {

// Calls `literal(text)` and `field(name, width)` for the pieces of a template; false on a
// malformed placeholder.
template <typename Literal, typename Field>
bool walkTemplate(std::string_view text, Literal literal, Field field, std::string& error) {
    size_t i = 0;
    while (i < text.size()) {
        const size_t open = text.find('{', i);
        literal(text.substr(i, open == std::string_view::npos ? std::string_view::npos : open - i));
        if (open == std::string_view::npos) break;
        const size_t close = text.find('}', open);
        if (close == std::string_view::npos) {
            error = "output template '" + std::string(text) + "': unclosed '{'";
            return false;
        }
        std::string_view inner = text.substr(open + 1, close - open - 1);
        const size_t colon = inner.find(':');
        const std::string_view name = inner.substr(0, colon);
        int width = 0;
        if (colon != std::string_view::npos) {
            const std::string_view spec = inner.substr(colon + 1);
            const auto [end, ec] = std::from_chars(spec.data(), spec.data() + spec.size(), width);
            if (name != "frame" || spec.empty() || ec != std::errc() || end != spec.data() + spec.size() || width < 0 ||
                width > 12) {
                error = "output template '" + std::string(text) + "': bad placeholder {" + std::string(inner) +
                        "} (use {frame}, {frame:05}, {culler} or {occlusion})";
                return false;
            }
        }
        if (name != "frame" && name != "culler" && name != "occlusion") {
            error = "output template '" + std::string(text) + "': unknown placeholder {" + std::string(inner) +
                    "} (use {frame}, {frame:05}, {culler} or {occlusion})";
            return false;
        }
        field(name, width);
        i = close + 1;
    }
    return true;
}

}  // namespace

std::optional<OutputTemplate> parseOutputTemplate(std::string_view text, std::string& error) {
    OutputTemplate t{std::string(text)};
    const bool ok = walkTemplate(
        text, [](std::string_view) {},
        [&](std::string_view name, int) {
            (name == "frame" ? t.hasFrame : name == "culler" ? t.hasCuller : t.hasOcclusion) = true;
        },
        error);
    if (!ok) return std::nullopt;
    return t;
}

std::string expandOutputTemplate(const OutputTemplate& t, int frame, std::string_view cullerSpec,
                                 std::string_view occluderSpec) {
    std::string out, unused;
    walkTemplate(
        t.text, [&](std::string_view s) { out += s; },
        [&](std::string_view name, int width) {
            if (name != "frame") {
                for (char c : name == "culler" ? cullerSpec : occluderSpec)
                    out += (c == ':' || c == ',' || c == '/') ? (c == ':' ? '_' : '+') : c;
                return;
            }
            std::string digits = std::to_string(frame);
            if (static_cast<int>(digits.size()) < width) digits.insert(0, static_cast<size_t>(width) - digits.size(), '0');
            out += digits;
        },
        unused);
    return out;
}

}  // namespace vfc
