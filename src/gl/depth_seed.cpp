#include "gl/depth_seed.h"

#include <algorithm>
#include <cmath>

#include "gl/gl_loader.h"

namespace vfc {

bool depthSeedWanted(DepthSeedMode mode) {
    return mode == DepthSeedMode::On || (mode == DepthSeedMode::Auto && !currentGlInfo().softwareRenderer());
}

PackedDepthSeed::~PackedDepthSeed() {
    if (texture_) glDeleteTextures(1, &texture_);
}

void PackedDepthSeed::upload(const float* depth, int width, int height, float margin) {
    const size_t pixels = static_cast<size_t>(width) * static_cast<size_t>(height);
    packed_.resize(pixels);
    // GL's own conversion of a depth to 24-bit unorm (round to nearest), the stencil byte 0. In
    // double: in float the product's last step is rounded (its ulp is 1 there), and 1 * (2^24 - 1)
    // + 0.5 rounds up to 2^24, which wraps to depth 0. Measured no slower: the loop is bound by
    // memory (about 1 ms for 1280x720 on the project's VM).
    constexpr double kSteps = 16777215.0;  // 2^24 - 1
    for (size_t i = 0; i < pixels; ++i) {
        const double d = std::clamp(static_cast<double>(depth[i]) + margin, 0.0, 1.0);
        packed_[i] = static_cast<uint32_t>(d * kSteps + 0.5) << 8;
    }
    GLint previous = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
    if (!texture_ || width != width_ || height != height_) {
        if (!texture_) glGenTextures(1, &texture_);
        glBindTexture(GL_TEXTURE_2D, texture_);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, width, height, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8,
                     nullptr);
        // Read by copying or texelFetch only: no filtering, no comparison, one level.
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
        width_ = width, height_ = height;
    }
    glBindTexture(GL_TEXTURE_2D, texture_);
    GLint alignment = 4;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, packed_.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
}

DepthSeedPass::~DepthSeedPass() {
    if (emptyVao_) glDeleteVertexArrays(1, &emptyVao_);
}

bool DepthSeedPass::init(std::string& error) {
    if (!program_.build("depth_reduce.vert.glsl", "depth_seed.frag.glsl", error)) return false;
    uDepth_ = program_.uniform("uDepth");
    uOrigin_ = program_.uniform("uOrigin");
    uMargin_ = program_.uniform("uMargin");
    if (!emptyVao_) glGenVertexArrays(1, &emptyVao_);
    return true;
}

SeedApplied DepthSeedPass::apply(const DepthSeed& seed) const {
    if (!program_.id() || !seed.texture) return SeedApplied::No;
    GLint viewport[4] = {};
    glGetIntegerv(GL_VIEWPORT, viewport);
    // At the origin only: the occluder drew at the origin, and a view drawn elsewhere (the viewer's
    // scene view beside its side bar in the window) rounds its vertices onto other sub-pixel
    // steps, so an edge may cover a pixel in one and not the other (docs/occlusion.md).
    if (viewport[0] != 0 || viewport[1] != 0 || viewport[2] != seed.width || viewport[3] != seed.height)
        return SeedApplied::No;
    GLint framebuffer = 0, type = GL_NONE, depthBits = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
    // The default framebuffer names its depth buffer GL_DEPTH, a framebuffer object its attachment;
    // the size of an absent one is an error to ask for.
    const GLenum attachment = framebuffer ? GL_DEPTH_ATTACHMENT : GL_DEPTH;
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    if (type == GL_NONE) return SeedApplied::No;
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE,
                                          &depthBits);
    if (depthBits < 24) return SeedApplied::No;
    if (seed.format == DepthSeed::Format::Packed && copyPacked(seed, viewport, framebuffer, type))
        return SeedApplied::Copied;
    drawFloat(seed, viewport);
    return SeedApplied::Drawn;
}

bool DepthSeedPass::copyPacked(const DepthSeed& seed, const int viewport[4], int32_t framebuffer, int32_t type) const {
    // RenderTarget's renderbuffer; the default framebuffer or a texture attachment is drawn into.
    if (!framebuffer || type != GL_RENDERBUFFER || !GLAD_GL_VERSION_4_3) return false;
    GLint name = 0;
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &name);
    GLint previous = 0, format = GL_NONE;
    glGetIntegerv(GL_RENDERBUFFER_BINDING, &previous);
    glBindRenderbuffer(GL_RENDERBUFFER, static_cast<GLuint>(name));
    GLint width = 0, height = 0, samples = 0;
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_INTERNAL_FORMAT, &format);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &width);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_HEIGHT, &height);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &samples);
    glBindRenderbuffer(GL_RENDERBUFFER, static_cast<GLuint>(previous));
    // What glCopyImageSubData demands, checked rather than left to fail: a copy that failed would
    // leave the frame over last frame's depth, for the caller skips the clear.
    if (format != GL_DEPTH24_STENCIL8 || samples != 0 || viewport[0] + seed.width > width ||
        viewport[1] + seed.height > height)
        return false;
    glCopyImageSubData(seed.texture, GL_TEXTURE_2D, 0, 0, 0, 0, static_cast<GLuint>(name), GL_RENDERBUFFER, 0,
                       viewport[0], viewport[1], 0, seed.width, seed.height, 1);
    return true;
}

void DepthSeedPass::drawFloat(const DepthSeed& seed, const int viewport[4]) const {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glDepthMask(GL_TRUE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    program_.use();
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, seed.texture);
    glUniform1i(uDepth_, 0);
    glUniform2i(uOrigin_, viewport[0], viewport[1]);
    // A Packed seed (margin 0) samples as floats too: the depth of a depth-stencil texture.
    glUniform1f(uMargin_, seed.margin);
    glBindVertexArray(emptyVao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    // Unbound so that no later pass samples the seed by accident; the renderer's own state back.
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthFunc(GL_LESS);
}

}  // namespace vfc
