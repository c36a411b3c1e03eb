#include "gl/box_queries.h"

#include <glm/gtc/type_ptr.hpp>

#include "gl/gl_loader.h"

namespace vfc {

BoxQueries::~BoxQueries() {
    if (!all_.empty()) glDeleteQueries(static_cast<GLsizei>(all_.size()), all_.data());
    if (vao_) glDeleteVertexArrays(1, &vao_);
}

bool BoxQueries::init(double sampleSpread, std::string& error) {
    slopeFactor_ = static_cast<float>(-4.0 * sampleSpread);
    if (!GLAD_GL_VERSION_3_3) {
        error = "the context has no GL_ANY_SAMPLES_PASSED occlusion queries (needs OpenGL 3.3)";
        return false;
    }
    if (!program_.build("box_query.vert.glsl", "depth_only.frag.glsl", error)) return false;
    uViewProjection_ = program_.uniform("uViewProjection");
    uBoxMin_ = program_.uniform("uBoxMin");
    uBoxSize_ = program_.uniform("uBoxSize");
    uDepthMargin_ = program_.uniform("uDepthMargin");
    if (!vao_) glGenVertexArrays(1, &vao_);
    target_ = GLAD_GL_VERSION_4_3 ? GL_ANY_SAMPLES_PASSED_CONSERVATIVE : GL_ANY_SAMPLES_PASSED;
    return true;
}

bool BoxQueries::conservative() const {
    return target_ == GL_ANY_SAMPLES_PASSED_CONSERVATIVE;
}

void BoxQueries::bindForQueries(const glm::mat4& viewProjection) {
    program_.use();
    glBindVertexArray(vao_);  // no attributes: the shader makes the corners
    glDepthMask(GL_FALSE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);  // the target may record item ids (DepthPass)
    glUniformMatrix4fv(uViewProjection_, 1, GL_FALSE, glm::value_ptr(viewProjection));
}

uint32_t BoxQueries::begin() {
    if (free_.empty()) {
        GLuint q = 0;
        glGenQueries(1, &q);
        all_.push_back(q);
        free_.push_back(q);
    }
    const uint32_t q = free_.back();
    free_.pop_back();
    glBeginQuery(target_, q);
    return q;
}

void BoxQueries::drawBoxes(std::span<const Box> boxes) {
    // box_query.vert.glsl's triangles wind clockwise seen from outside the box.
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CW);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(slopeFactor_, 0.0f);
    for (const Box& b : boxes) {
        glUniform3fv(uBoxMin_, 1, glm::value_ptr(b.box.min));
        const glm::vec3 size = b.box.max - b.box.min;
        glUniform3fv(uBoxSize_, 1, glm::value_ptr(size));
        glUniform1f(uDepthMargin_, b.depthMargin);
        glDrawArrays(GL_TRIANGLES, 0, 36);
    }
    // Back to the GL's defaults, which every other pass draws with (none sets these).
    glPolygonOffset(0.0f, 0.0f);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glFrontFace(GL_CCW);
    glDisable(GL_CULL_FACE);
}

void BoxQueries::end() {
    glEndQuery(target_);
}

bool BoxQueries::available(uint32_t query) const {
    GLuint ready = 0;
    glGetQueryObjectuiv(query, GL_QUERY_RESULT_AVAILABLE, &ready);
    return ready != 0;
}

bool BoxQueries::anySamplesPassed(uint32_t query) const {
    GLuint passed = 0;
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &passed);
    return passed != 0;
}

void BoxQueries::release(uint32_t query) {
    free_.push_back(query);
}

}  // namespace vfc
