#include "vfc/cull/vfc_options.h"

namespace vfc {

std::optional<uint32_t> parseVfcOptions(std::string_view text, uint32_t allowed, std::string& error) {
    if (text.empty() || text == "none") return 0u;
    if (text == "all") return allowed;
    uint32_t bits = 0;
    while (!text.empty()) {
        const size_t comma = text.find(',');
        const std::string_view key = text.substr(0, comma);
        const VfcOptionInfo* info = nullptr;
        for (const auto& o : kVfcOptionInfo)
            if (o.key == key) info = &o;
        if (!info) {
            // all and none are whole lists, not items of one.
            error = key == "all" || key == "none" ? "'" + std::string(key) + "' stands alone, not in a list"
                    : key.empty()                 ? std::string("an empty option in the list")
                                                  : "unknown option '" + std::string(key) + "'";
            return std::nullopt;
        }
        if (!(allowed & info->bit)) {
            error = "option '" + std::string(key) + "' does not apply to this culler";
            return std::nullopt;
        }
        bits |= info->bit;
        text = comma == std::string_view::npos ? std::string_view{} : text.substr(comma + 1);
    }
    return bits;
}

std::string formatVfcOptions(uint32_t bits) {
    std::string out;
    for (const auto& o : kVfcOptionInfo) {
        if (!(bits & o.bit)) continue;
        if (!out.empty()) out += ',';
        out += o.key;
    }
    return out;
}

std::string formatCullerSpec(std::string_view name, uint32_t bits) {
    const std::string options = formatVfcOptions(bits);
    return options.empty() ? std::string(name) : std::string(name) + ":" + options;
}

}  // namespace vfc
