#pragma once
// A linked program from embedded sources, vertex + fragment or compute, with its uniform locations
// looked up once.

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

namespace vfc {

// The batched submission's variant of a geometry vertex shader (docs/drawing.md): GL 4.3 for
// storage buffers, and VFC_INDIRECT to read the per-draw data from them instead of uniforms.
inline constexpr std::string_view kIndirectVertexVariant = "#version 430 core\n#define VFC_INDIRECT 1\n#line 2";
// item_id.vert.glsl drawing leaves for occlusion queries (DepthPass::bindForQueries), per-leaf and
// batched.
inline constexpr std::string_view kQueryVertexVariant = "#version 330 core\n#define VFC_QUERY_MARGIN 1\n#line 2";
inline constexpr std::string_view kIndirectQueryVertexVariant =
    "#version 430 core\n#define VFC_INDIRECT 1\n#define VFC_QUERY_MARGIN 1\n#line 2";
// scene.frag.glsl for a scene without a textured material: no texture lookup, so the texture
// coordinates leave the program too. The same pixels, less shader work per triangle on software GL
// (docs/drawing.md, "Scenes without textures").
inline constexpr std::string_view kNoTexturesFragmentVariant = "#version 330 core\n#define VFC_NO_TEXTURES 1\n#line 2";

class ShaderProgram {
public:
    ShaderProgram() = default;
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;
    ~ShaderProgram();

    // Compiles and links shaders/`vertexFile` and shaders/`fragmentFile`. False with `error`
    // holding the file name and the driver's log. A non-empty `vertexVersionLine` replaces the vertex
    // shader's first line (its #version): one source, several variants, e.g. kIndirectVertexVariant;
    // `fragmentVersionLine` does the same for the fragment shader (kNoTexturesFragmentVariant).
    bool build(std::string_view vertexFile, std::string_view fragmentFile, std::string& error,
               std::string_view vertexVersionLine = {}, std::string_view fragmentVersionLine = {});
    // Compiles and links the compute shader shaders/`computeFile` alone; the same errors.
    bool buildCompute(std::string_view computeFile, std::string& error);
    void use() const;
    [[nodiscard]] int32_t uniform(const char* name) const;  // -1 when unused or absent
    [[nodiscard]] uint32_t id() const { return program_; }

private:
    // Links the compiled `shaders` (all non-zero, deleted here) into program_; `what` names them in
    // the error.
    bool link(std::initializer_list<uint32_t> shaders, const std::string& what, std::string& error);
    uint32_t program_ = 0;
};

}  // namespace vfc
