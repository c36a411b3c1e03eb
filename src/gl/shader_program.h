#pragma once
// A linked vertex + fragment program from embedded sources, with its uniform locations looked up
// once.

#include <cstdint>
#include <string>
#include <string_view>

namespace vfc {

class ShaderProgram {
public:
    ShaderProgram() = default;
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;
    ~ShaderProgram();

    // Compiles and links shaders/`vertexFile` and shaders/`fragmentFile`. False with `error`
    // holding the file name and the driver's log.
    bool build(std::string_view vertexFile, std::string_view fragmentFile, std::string& error);
    void use() const;
    [[nodiscard]] int32_t uniform(const char* name) const;  // -1 when unused or absent
    [[nodiscard]] uint32_t id() const { return program_; }

private:
    uint32_t program_ = 0;
};

}  // namespace vfc
