#include "gl/render_target.h"

#include "gl/gl_loader.h"

namespace vfc {

RenderTarget::~RenderTarget() { destroy(); }

void RenderTarget::destroy() {
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
    if (color_) glDeleteRenderbuffers(1, &color_);
    if (depth_) glDeleteRenderbuffers(1, &depth_);
    fbo_ = color_ = depth_ = 0;
    width_ = height_ = 0;
}

bool RenderTarget::create(int width, int height, std::string& error, ColorFormat format) {
    destroy();
    // Only this call's errors count below (earlier ones are dropped: callers check their own).
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {}
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    if (width <= 0 || height <= 0) {
        error = "resolution " + std::to_string(width) + "x" + std::to_string(height) + " is empty";
        return false;
    }
    if (width > maxSize || height > maxSize) {
        error = "resolution " + std::to_string(width) + "x" + std::to_string(height) + " exceeds the driver's limit of " +
                std::to_string(maxSize);
        return false;
    }
    glGenRenderbuffers(1, &color_);
    glBindRenderbuffer(GL_RENDERBUFFER, color_);
    glRenderbufferStorage(GL_RENDERBUFFER, format == ColorFormat::R32ui ? GL_R32UI : GL_RGBA8, width, height);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE || glGetError() != GL_NO_ERROR) {
        error = "cannot create a " + std::to_string(width) + "x" + std::to_string(height) + " framebuffer";
        destroy();
        return false;
    }
    width_ = width;
    height_ = height;
    return true;
}

void RenderTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, width_, height_);
}

}  // namespace vfc
