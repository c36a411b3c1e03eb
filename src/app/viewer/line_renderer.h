#pragma once
// Draws debug lines (debug_lines.h) over the scene, depth-tested against it. The viewer's only GL
// code outside src/gl besides the ImGui backend; it uses vfc_gl's shader program and loader.

#include "app/viewer/debug_lines.h"
#include "gl/shader_program.h"

#include <string>
#include <vector>

namespace vfc {

class LineRenderer {
public:
    LineRenderer() = default;
    LineRenderer(const LineRenderer&) = delete;
    LineRenderer& operator=(const LineRenderer&) = delete;
    ~LineRenderer();

    bool init(std::string& error);  // in the current context
    void draw(const std::vector<LineVertex>& lines, const glm::mat4& viewProjection);

private:
    ShaderProgram program_;
    int32_t uViewProjection_ = -1;
    uint32_t vao_ = 0, vbo_ = 0;
};

}  // namespace vfc
