#include "gl/item_id_render.h"

#include "gl/gl_loader.h"
#include "draw/leaf_draw_items.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <limits>

namespace vfc {

bool ItemIdRenderer::init(const Scene& scene, std::string& error) {
    if (!program_.build("item_id.vert.glsl", "item_id.frag.glsl", error)) return false;
    // Per-leaf always: every item carries its own leaf id as a uniform.
    if (!gpu_.upload(scene, SubmitMode::PerLeaf, error)) return false;
    scene_ = &scene;
    uViewProjection_ = program_.uniform("uViewProjection");
    uModel_ = program_.uniform("uModel");
    uId_ = program_.uniform("uId");
    return true;
}

bool ItemIdRenderer::render(const SceneHierarchy& h, const CameraPose& pose, const Projection& projection, int width,
                            int height, ItemIdFrame& out, std::string& error) {
    if (target_.width() != width || target_.height() != height) {
        if (!target_.create(width, height, error, ColorFormat::R32ui)) return false;
    }
    target_.bind();
    // Renderer::draw's depth state; no clip plane (the oracle judges the whole scene).
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    const GLuint background[4] = {0, 0, 0, 0};
    glClearBufferuiv(GL_COLOR, 0, background);
    glClear(GL_DEPTH_BUFFER_BIT);

    program_.use();
    gpu_.bind();
    const glm::mat4 viewProjection{projection.matrix() * pose.viewMatrix()};
    glUniformMatrix4fv(uViewProjection_, 1, GL_FALSE, glm::value_ptr(viewProjection));
    const uint32_t leafCount = h.bvh.leafCount();
    uint32_t lastTransform = std::numeric_limits<uint32_t>::max();
    forEachLeafDrawItem(*scene_, h, 0, leafCount, [&](uint32_t leaf, const DrawItem& d) {
        if (d.transform != lastTransform) {
            glUniformMatrix4fv(uModel_, 1, GL_FALSE, glm::value_ptr(gpu_.transforms()[d.transform].model));
            lastTransform = d.transform;
        }
        glUniform1ui(uId_, leaf + 1);
        gpu_.draw(d);
    });
    glBindVertexArray(0);

    out.width = width;
    out.height = height;
    out.ids.assign(static_cast<size_t>(width) * static_cast<size_t>(height), 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width, height, GL_RED_INTEGER, GL_UNSIGNED_INT, out.ids.data());
    // GL's row 0 is the bottom; flip to the top-down order readPixels gives colour images.
    const auto row = static_cast<size_t>(width);
    for (int y = 0; y < height / 2; ++y) {
        auto* a = out.ids.data() + static_cast<size_t>(y) * row;
        std::swap_ranges(a, a + row, out.ids.data() + static_cast<size_t>(height - 1 - y) * row);
    }
    out.pixelCount.assign(leafCount, 0);
    for (const uint32_t id : out.ids)
        if (id != 0 && id <= leafCount) ++out.pixelCount[id - 1];
    out.visibleLeaves.clear();
    for (uint32_t leaf = 0; leaf < leafCount; ++leaf)
        if (out.pixelCount[leaf] != 0) out.visibleLeaves.push_back(leaf);
    if (glGetError() != GL_NO_ERROR) {
        error = "the item-id render raised a GL error";
        return false;
    }
    return true;
}

}  // namespace vfc
