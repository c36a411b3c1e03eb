#pragma once
// GLSL sources embedded at build time from shaders/*.glsl (src/gl/embed_shaders.cmake).

#include <string_view>

namespace vfc {

// The source of shaders/`fileName` (e.g. "scene.vert.glsl"); empty when there is none.
[[nodiscard]] std::string_view embeddedShader(std::string_view fileName);

}  // namespace vfc
