#pragma once
// File-name templates for captured frames: 'frames/{frame:05}.png' -> frames/00042.png.
// Placeholders: {frame} (decimal), {frame:0N} or {frame:N} (zero-padded to N digits), and
// {culler} and {occlusion} (the culler's and the occluder's spec with ':' and ',' made file-name
// safe).

#include <optional>
#include <string>
#include <string_view>

namespace vfc {

struct OutputTemplate {
    std::string text;
    bool hasFrame = false, hasCuller = false, hasOcclusion = false;
};

// Null with `error` for an unknown or malformed placeholder.
[[nodiscard]] std::optional<OutputTemplate> parseOutputTemplate(std::string_view text, std::string& error);
[[nodiscard]] std::string expandOutputTemplate(const OutputTemplate& t, int frame, std::string_view cullerSpec,
                                               std::string_view occluderSpec = "none");

}  // namespace vfc
