#pragma once
// Where things are on screen, for tests: the viewer's scene viewport, the side bar and each plot
// with the colour of its curve, in framebuffer pixels with the origin at the top left (as in a
// screenshot). The panels record into it while they draw; the `ui-layout FILE` script command
// writes it, one rectangle a line:
//   NAME X Y W H [RRGGBB]
// No ImGui here, so the test tools read it without a GL context.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vfc {

struct UiRect {
    std::string name;  // "scene", "sidebar", "plot.frame_ms", ...
    int x = 0, y = 0, w = 0, h = 0;
    std::optional<uint32_t> curveRgb;  // 0xRRGGBB of the curve a plot draws
};

struct UiLayout {
    std::vector<UiRect> rects;
    void add(UiRect r) { rects.push_back(std::move(r)); }
    [[nodiscard]] const UiRect* find(std::string_view name) const;
};

[[nodiscard]] std::string formatUiLayout(const UiLayout& layout);
// Null with `error` naming the line when a line is malformed. Lines starting with '#' are comments.
[[nodiscard]] std::optional<UiLayout> parseUiLayout(std::string_view text, std::string& error);

}  // namespace vfc
