#include "app/viewer/line_renderer.h"

#include "gl/gl_loader.h"

#include <glm/gtc/type_ptr.hpp>

#include <cstddef>

namespace vfc {

LineRenderer::~LineRenderer() {
    if (vbo_) glDeleteBuffers(1, &vbo_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
}

bool LineRenderer::init(std::string& error) {
    if (!program_.build("lines.vert.glsl", "lines.frag.glsl", error)) return false;
    uViewProjection_ = program_.uniform("uViewProjection");
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                          reinterpret_cast<const void*>(offsetof(LineVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                          reinterpret_cast<const void*>(offsetof(LineVertex, color)));
    glBindVertexArray(0);
    return true;
}

void LineRenderer::draw(const std::vector<LineVertex>& lines, const glm::mat4& viewProjection) {
    if (lines.empty()) return;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    program_.use();
    glUniformMatrix4fv(uViewProjection_, 1, GL_FALSE, glm::value_ptr(viewProjection));
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    // Rebuilt every frame: orphan the old storage so the driver need not wait for it.
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lines.size() * sizeof(LineVertex)), lines.data(),
                 GL_STREAM_DRAW);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines.size()));
    glBindVertexArray(0);
}

}  // namespace vfc
