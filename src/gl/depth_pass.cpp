#include "gl/depth_pass.h"

#include <chrono>
#include <iterator>
#include <glm/gtc/type_ptr.hpp>
#include <limits>

#include "gl/gl_loader.h"
#include "draw/leaf_draw_items.h"

namespace vfc {

// What the passes change of the caller's state, put back when they are done: framebuffers,
// viewport, masks, and the capabilities a frame may have left on. The program, the vertex array and
// the texture bindings are not restored: every pass of the renderer binds its own.
class DepthPass::SavedTargetState {
public:
    SavedTargetState() {
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_);
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_);
        glGetIntegerv(GL_VIEWPORT, viewport_);
        glGetBooleanv(GL_COLOR_WRITEMASK, mask_);
        glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask_);
        glGetIntegerv(GL_POLYGON_MODE, polygonMode_);
        for (size_t i = 0; i < std::size(kCapabilities); ++i) enabled_[i] = glIsEnabled(kCapabilities[i]);
    }
    SavedTargetState(const SavedTargetState&) = delete;
    SavedTargetState& operator=(const SavedTargetState&) = delete;
    ~SavedTargetState() {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_));
        glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_));
        glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
        glColorMask(mask_[0], mask_[1], mask_[2], mask_[3]);
        glDepthMask(depthMask_);
        glPolygonMode(GL_FRONT_AND_BACK, static_cast<GLenum>(polygonMode_[0]));
        for (size_t i = 0; i < std::size(kCapabilities); ++i)
            (enabled_[i] ? glEnable : glDisable)(kCapabilities[i]);
    }
    // The state a depth pass must have whatever the caller left: a scissor would keep old depth
    // outside its box, a polygon offset or depth clamp would write depth the frame does not have.
    // Colour writes stay off unless the pass records item ids.
    static void setPassState(bool writeColour = false) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
        glDisable(GL_CULL_FACE);
        glDisable(GL_SCISSOR_TEST);
        glDisable(GL_POLYGON_OFFSET_FILL);
        glDisable(GL_DEPTH_CLAMP);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        const GLboolean c = writeColour ? GL_TRUE : GL_FALSE;
        glColorMask(c, c, c, c);
    }

private:
    static constexpr GLenum kCapabilities[] = {GL_DEPTH_TEST,         GL_BLEND,         GL_CULL_FACE, GL_SCISSOR_TEST,
                                               GL_POLYGON_OFFSET_FILL, GL_DEPTH_CLAMP};
    GLint draw_ = 0, read_ = 0;
    GLint viewport_[4] = {};
    GLboolean mask_[4] = {};
    GLboolean depthMask_ = GL_TRUE;
    GLint polygonMode_[2] = {GL_FILL, GL_FILL};
    bool enabled_[std::size(kCapabilities)] = {};
};

namespace {

uint32_t makeTexture(GLenum internalFormat, GLenum format, int width, int height, GLenum type = GL_FLOAT) {
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internalFormat), width, height, 0, format, type, nullptr);
    // Fetched with texelFetch only; no filtering, no depth comparison, one level.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    glBindTexture(GL_TEXTURE_2D, 0);
    return t;
}

}  // namespace

DepthPass::DepthPass() = default;

DepthPass::~DepthPass() {
    destroyTargets();
    if (emptyVao_) glDeleteVertexArrays(1, &emptyVao_);
}

void DepthPass::destroyTargets() {
    for (const Level& l : levels_) {
        glDeleteFramebuffers(1, &l.fbo);
        glDeleteTextures(1, &l.texture);
    }
    levels_.clear();
    if (depthFbo_) glDeleteFramebuffers(1, &depthFbo_);
    if (depthTexture_) glDeleteTextures(1, &depthTexture_);
    if (idTexture_) glDeleteTextures(1, &idTexture_);
    depthFbo_ = depthTexture_ = idTexture_ = 0;
    width_ = height_ = 0;
}

bool DepthPass::init(const Scene& scene, const SceneGpu& gpu, std::string& error, DepthPassOutput output) {
    // The program variant and the submission path must agree: both are fixed here, from the
    // upload the pass is built on (an occluder is rebuilt when the renderer re-uploads).
    indirect_ = gpu.hasIndirectRecords();
    if (itemIds_ != (output == DepthPassOutput::DepthAndItemIds)) destroyTargets();  // resize() makes the right ones
    itemIds_ = output == DepthPassOutput::DepthAndItemIds;
    if (!depthProgram_.build("item_id.vert.glsl", itemIds_ ? "depth_ids.frag.glsl" : "depth_only.frag.glsl", error,
                             indirect_ ? kIndirectVertexVariant : ""))
        return false;
    if (!reduceProgram_.build("depth_reduce.vert.glsl", "depth_reduce.frag.glsl", error)) return false;
    // uDrawItem is -1 when nothing reads it (depth only)
    depthUniforms_ = {depthProgram_.uniform("uViewProjection"), depthProgram_.uniform("uModel"),
                      depthProgram_.uniform("uDrawItem")};
    queryUniforms_ = {};  // enableQueries()
    if (itemIds_ && !indirect_ && depthUniforms_.drawItem < 0) {  // every pixel would name item 0: owners lost
        error = "item_id.vert.glsl: the depth pass's uDrawItem uniform is missing";
        return false;
    }
    uSource_ = reduceProgram_.uniform("uSource");
    uSourceSize_ = reduceProgram_.uniform("uSourceSize");
    if (!emptyVao_) glGenVertexArrays(1, &emptyVao_);
    scene_ = &scene;
    gpu_ = &gpu;
    return true;
}

bool DepthPass::resize(int width, int height, std::string& error) {
    if (width == width_ && height == height_ && depthFbo_) return true;
    destroyTargets();
    if (width <= 0 || height <= 0) {
        error = "the depth pass needs a non-empty view, not " + std::to_string(width) + "x" + std::to_string(height);
        return false;
    }
    const SavedTargetState saved;
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {}  // only this function's errors count below
    auto complete = [&](GLuint fbo) {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        return glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    };
    bool ok = true;
    depthTexture_ = makeTexture(GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, width, height);
    glGenFramebuffers(1, &depthFbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, depthFbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depthTexture_, 0);
    if (itemIds_) {
        idTexture_ = makeTexture(GL_R32UI, GL_RED_INTEGER, width, height, GL_UNSIGNED_INT);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, idTexture_, 0);
        glDrawBuffer(GL_COLOR_ATTACHMENT0);
        glReadBuffer(GL_COLOR_ATTACHMENT0);
    } else {
        glDrawBuffer(GL_NONE);
        glReadBuffer(GL_NONE);
    }
    ok = complete(depthFbo_);
    for (int w = width, h = height; ok && (w > 1 || h > 1);) {
        w = (w + 1) / 2, h = (h + 1) / 2;
        Level l{w, h, makeTexture(GL_R32F, GL_RED, w, h), 0};
        glGenFramebuffers(1, &l.fbo);
        glBindFramebuffer(GL_FRAMEBUFFER, l.fbo);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, l.texture, 0);
        levels_.push_back(l);
        ok = complete(l.fbo);
    }
    if (!ok || glGetError() != GL_NO_ERROR) {
        destroyTargets();
        error = "cannot create a " + std::to_string(width) + "x" + std::to_string(height) + " depth pyramid";
        return false;
    }
    width_ = width;
    height_ = height;
    return true;
}

void DepthPass::draw(const SceneHierarchy& h, const VisibleSet& leaves, const glm::mat4& viewProjection,
                     DrawCounters& counters) {
    const auto t0 = std::chrono::steady_clock::now();
    begin(viewProjection);
    counters = {};
    drawRanges(h, leaves.ranges(), counters);
    end();
    counters.submitMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void DepthPass::drawMore(const SceneHierarchy& h, const VisibleSet& leaves, const glm::mat4& viewProjection,
                         DrawCounters& counters) {
    const auto t0 = std::chrono::steady_clock::now();
    bindTarget(viewProjection);
    bindForDrawing();
    drawRanges(h, leaves.ranges(), counters);
    end();
    counters.submitMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void DepthPass::begin(const glm::mat4& viewProjection) {
    bindTarget(viewProjection);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    if (itemIds_) {
        const GLuint nothing[4] = {0, 0, 0, 0};
        glClearBufferuiv(GL_COLOR, 0, nothing);
    }
    bindForDrawing();
}

void DepthPass::bindTarget(const glm::mat4& viewProjection) {
    saved_ = std::make_unique<SavedTargetState>();
    viewProjection_ = viewProjection;
    glBindFramebuffer(GL_FRAMEBUFFER, depthFbo_);
    glViewport(0, 0, width_, height_);
    SavedTargetState::setPassState(itemIds_);  // Renderer::draw's depth state, and nothing else on
}

void DepthPass::bindForDrawing() {
    glDepthMask(GL_TRUE);
    const GLboolean ids = itemIds_ ? GL_TRUE : GL_FALSE;  // queries in between turn colour off
    glColorMask(ids, ids, ids, ids);
    bindLeafProgram(depthProgram_, depthUniforms_);
}

bool DepthPass::enableQueries(std::string& error) {
    if (!queryProgram_.build("item_id.vert.glsl", "depth_only.frag.glsl", error,
                             indirect_ ? kIndirectQueryVertexVariant : kQueryVertexVariant))
        return false;
    queryUniforms_ = {queryProgram_.uniform("uViewProjection"), queryProgram_.uniform("uModel"), -1};
    uDepthMargin_ = queryProgram_.uniform("uDepthMargin");
    return true;
}

void DepthPass::bindForQueries(float depthMargin) {
    glDepthMask(GL_FALSE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    bindLeafProgram(queryProgram_, queryUniforms_);
    glUniform1f(uDepthMargin_, depthMargin);
}

void DepthPass::bindLeafProgram(const ShaderProgram& program, const LeafUniforms& uniforms) {
    program.use();
    gpu_->bind();
    bound_ = uniforms;
    glUniformMatrix4fv(bound_.viewProjection, 1, GL_FALSE, glm::value_ptr(viewProjection_));
    lastTransform_ = std::numeric_limits<uint32_t>::max();
}

void DepthPass::drawLeaves(const SceneHierarchy& h, uint32_t begin, uint32_t end, DrawCounters& counters) {
    const LeafRange range{begin, end};
    drawRanges(h, {&range, 1}, counters);
}

void DepthPass::drawRanges(const SceneHierarchy& h, std::span<const LeafRange> ranges, DrawCounters& counters) {
    if (indirect_) {
        submitter_.draw(*scene_, *gpu_, h, ranges, {}, counters);  // no texture sampled: one batch
        return;
    }
    // Per-leaf: the vertex array bindForDrawing() or bindForQueries() bound (the submitter binds
    // its own).
    for (const LeafRange& r : ranges) {
        forEachLeafDrawItem(*scene_, h, r.begin, r.end, [&](uint32_t, const DrawItem& d) {
            if (d.transform != lastTransform_) {
                glUniformMatrix4fv(bound_.model, 1, GL_FALSE, glm::value_ptr(gpu_->transforms()[d.transform].model));
                lastTransform_ = d.transform;
            }
            if (bound_.drawItem >= 0) glUniform1ui(bound_.drawItem, static_cast<GLuint>(&d - scene_->drawItems.data()));
            gpu_->draw(d);
            ++counters.drawCalls;
            ++counters.commands;
            counters.triangles += d.indexCount / 3;
        });
    }
}

void DepthPass::end() {
    glBindVertexArray(0);
    saved_.reset();
}

void DepthPass::readDepth(std::vector<float>& out) const { readDepth(0, 0, width_ - 1, height_ - 1, out); }

void DepthPass::readDepth(int x0, int y0, int x1, int y1, std::vector<float>& out) const {
    out.resize(static_cast<size_t>(x1 - x0 + 1) * static_cast<size_t>(y1 - y0 + 1));
    readPixels(x0, y0, x1, y1, GL_DEPTH_COMPONENT, GL_FLOAT, out.data());
}

void DepthPass::readItemIds(int x0, int y0, int x1, int y1, std::vector<uint32_t>& out) const {
    const size_t pixels = static_cast<size_t>(x1 - x0 + 1) * static_cast<size_t>(y1 - y0 + 1);
    if (!itemIds_) {  // nothing recorded: no pixel has an owner
        out.assign(pixels, 0);
        return;
    }
    out.resize(pixels);  // overwritten whole by the read: no fill
    readPixels(x0, y0, x1, y1, GL_RED_INTEGER, GL_UNSIGNED_INT, out.data());
}

void DepthPass::readPixels(int x0, int y0, int x1, int y1, uint32_t format, uint32_t type, void* out) const {
    const SavedTargetState saved;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, depthFbo_);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(x0, y0, x1 - x0 + 1, y1 - y0 + 1, format, type, out);
}

bool DepthPass::reduceAndRead(int firstLevel, std::vector<std::vector<float>>& out, std::string& error) {
    const SavedTargetState saved;
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {}  // only this pass's errors count below
    SavedTargetState::setPassState();
    glDisable(GL_DEPTH_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    reduceProgram_.use();
    glUniform1i(uSource_, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindVertexArray(emptyVao_);
    uint32_t source = depthTexture_;
    int sourceWidth = width_, sourceHeight = height_;
    for (const Level& l : levels_) {
        glBindFramebuffer(GL_FRAMEBUFFER, l.fbo);
        glViewport(0, 0, l.width, l.height);
        glBindTexture(GL_TEXTURE_2D, source);
        glUniform2i(uSourceSize_, sourceWidth, sourceHeight);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        source = l.texture;
        sourceWidth = l.width, sourceHeight = l.height;
    }
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    out.clear();
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    for (size_t k = static_cast<size_t>(firstLevel) - 1; k < levels_.size(); ++k) {
        const Level& l = levels_[k];
        std::vector<float> level(static_cast<size_t>(l.width) * static_cast<size_t>(l.height));
        glBindFramebuffer(GL_READ_FRAMEBUFFER, l.fbo);
        glReadBuffer(GL_COLOR_ATTACHMENT0);
        glReadPixels(0, 0, l.width, l.height, GL_RED, GL_FLOAT, level.data());
        out.push_back(std::move(level));
    }
    if (glGetError() != GL_NO_ERROR) {
        error = "the GPU depth reduction raised a GL error";
        return false;
    }
    return true;
}

}  // namespace vfc
