#include "gl/shader_sources.h"

namespace vfc {
namespace {
struct EmbeddedShader {
    std::string_view name, source;
};
constexpr EmbeddedShader kShaders[] = {
#include "gl/embedded_shaders.inc"
};
}  // namespace

std::string_view embeddedShader(std::string_view fileName) {
    for (const auto& s : kShaders)
        if (s.name == fileName) return s.source;
    return {};
}

}  // namespace vfc
