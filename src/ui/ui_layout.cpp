#include "ui/ui_layout.h"

#include <cstdio>
#include <sstream>

namespace vfc {

const UiRect* UiLayout::find(std::string_view name) const {
    for (const UiRect& r : rects)
        if (r.name == name) return &r;
    return nullptr;
}

std::string formatUiLayout(const UiLayout& layout) {
    std::string out = "# NAME X Y W H [RRGGBB]: framebuffer pixels, origin top left\n";
    for (const UiRect& r : layout.rects) {
        char line[160];
        std::snprintf(line, sizeof line, "%s %d %d %d %d", r.name.c_str(), r.x, r.y, r.w, r.h);
        out += line;
        if (r.curveRgb) {
            std::snprintf(line, sizeof line, " %06x", static_cast<unsigned>(*r.curveRgb));
            out += line;
        }
        out += '\n';
    }
    return out;
}

std::optional<UiLayout> parseUiLayout(std::string_view text, std::string& error) {
    UiLayout layout;
    std::istringstream in{std::string(text)};
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        UiRect r;
        std::string colour;
        if (!(words >> r.name >> r.x >> r.y >> r.w >> r.h) || r.w < 0 || r.h < 0) {
            error = "layout line " + std::to_string(n) + ": expected NAME X Y W H [RRGGBB]";
            return std::nullopt;
        }
        if (words >> colour) {
            size_t used = 0;
            try {
                r.curveRgb = static_cast<uint32_t>(std::stoul(colour, &used, 16));
            } catch (const std::exception&) {
                used = 0;
            }
            if (used != colour.size() || colour.size() != 6) {
                error = "layout line " + std::to_string(n) + ": bad colour '" + colour + "'";
                return std::nullopt;
            }
        }
        layout.add(std::move(r));
    }
    return layout;
}

}  // namespace vfc
