#pragma once
// Internal to the path readers: the line and number rules the CSV and OSG readers share, so that
// both are equally strict and report problems the same way ("FILE:LINE: reason").

#include "camera/camera_path.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vfc::path_text {

struct Line {
    int number = 0;         // 1-based, as an editor shows it
    std::string_view text;  // without the line ending, trimmed of spaces and tabs
};

// Splits `text` into lines (LF or CRLF), dropping a UTF-8 byte-order mark, blank lines and lines
// whose first non-blank character is '#'.
[[nodiscard]] std::vector<Line> contentLines(std::string_view text);

// Splits on `separator`, or on runs of spaces and tabs when it is ' '. Fields are trimmed.
[[nodiscard]] std::vector<std::string_view> splitFields(std::string_view line, char separator);

// A finite double spelled completely by `field` (no trailing characters), or the reason why not.
[[nodiscard]] std::optional<std::string> parseFinite(std::string_view field, double& out);

[[nodiscard]] std::string located(std::string_view fileName, int line, std::string_view reason);

// `v` as %.*g text; with the default 17 digits it reads back bit for bit.
[[nodiscard]] std::string formatNumber(double v, int precision = 17);

// Checks `k` against the keyframe before it (keyframeError), normalizes its orientation and
// appends it; the error names the file and line.
[[nodiscard]] std::optional<std::string> appendKeyframe(CameraPath& path, Keyframe k, std::string_view fileName,
                                                        int line);

}  // namespace vfc::path_text
