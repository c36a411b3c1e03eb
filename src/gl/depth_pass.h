#pragma once
// An occluder's depth pass: draws the depth of a set of leaves into a private depth texture,
// through the same vertex transform and draw order as Renderer::draw, and hands the result back to
// the CPU, either whole (a read-back) or as a max-depth pyramid reduced on the GPU by fragment
// passes. Optionally it also records which draw item owns each pixel of that depth (its index + 1,
// 0 where nothing was drawn), so an occluder can tell which leaves the depth holds the fragments
// of. It saves and restores the caller's framebuffers, viewport, colour and depth masks, polygon
// mode, and depth test, blending, face culling, scissor, polygon offset and depth clamp, so it can
// run between a frustum culler and the frame's own draw (the program, vertex array and texture
// bindings it leaves changed: the renderer binds its own).

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "gl/depth_seed.h"
#include "gl/draw_counters.h"
#include "gl/indirect_submitter.h"
#include "gl/scene_gpu.h"
#include "gl/shader_program.h"
#include "vfc/scene/scene.h"
#include "vfc/scene/visible_set.h"

namespace vfc {

// What the pass writes besides depth.
enum class DepthPassOutput : uint8_t { DepthOnly, DepthAndItemIds };

class DepthPass {
public:
    DepthPass();
    DepthPass(const DepthPass&) = delete;
    DepthPass& operator=(const DepthPass&) = delete;
    ~DepthPass();

    // `gpu` holds `scene`'s buffers (the renderer's); both must outlive the pass, which submits the
    // way `gpu` was uploaded for (per-leaf, or indirect for indirect and gpu: its leaf sets are the
    // CPU's, docs/drawing.md). False with a one-line `error`.
    bool init(const Scene& scene, const SceneGpu& gpu, std::string& error,
              DepthPassOutput output = DepthPassOutput::DepthOnly);
    // (Re)creates the depth texture (and the item-id texture, with DepthAndItemIds) and the
    // pyramid levels for a width x height view.
    bool resize(int width, int height, std::string& error);
    [[nodiscard]] int width() const { return width_; }
    [[nodiscard]] int height() const { return height_; }

    // Clears depth to the far plane and draws the depth of `leaves` (of `h`).
    void draw(const SceneHierarchy& h, const VisibleSet& leaves, const glm::mat4& viewProjection,
              DrawCounters& counters);
    // Draws the depth of more leaves over what the depth buffer holds (no clear), adding to
    // `counters`.
    void drawMore(const SceneHierarchy& h, const VisibleSet& leaves, const glm::mat4& viewProjection,
                  DrawCounters& counters);

    // The same in steps, for occluders that interleave drawing with queries (chc++): begin()
    // saves the caller's state, binds and clears the depth buffer; bindForDrawing() (again after
    // other passes changed the program) readies leaf drawing; drawLeaves adds leaves [begin, end)
    // to `counters`; end() restores the caller's state.
    void begin(const glm::mat4& viewProjection);
    void bindForDrawing();
    void drawLeaves(const SceneHierarchy& h, uint32_t begin, uint32_t end, DrawCounters& counters);
    void drawRanges(const SceneHierarchy& h, std::span<const LeafRange> ranges, DrawCounters& counters);
    // Builds the program bindForQueries() needs (after init; again after each init). False with a
    // one-line `error`.
    bool enableQueries(std::string& error);
    // Readies drawing leaves for an occlusion query instead (between begin() and end(), inside
    // the caller's glBeginQuery; after enableQueries()): the same fragments as drawLeaves, moved
    // `depthMargin` (window depth) towards the viewer, writing neither depth nor item ids.
    // drawLeaves then draws them.
    void bindForQueries(float depthMargin);
    void end();
    // The whole depth image, width x height window depths, row 0 at the bottom.
    void readDepth(std::vector<float>& out) const;
    // Its pixels [x0, x1] x [y0, y1] (inclusive, inside the image), rows bottom first.
    void readDepth(int x0, int y0, int x1, int y1, std::vector<float>& out) const;
    // With DepthAndItemIds: the owning draw items of the same pixels (scene draw-item index + 1;
    // 0 where nothing was drawn), rows bottom first.
    void readItemIds(int x0, int y0, int x1, int y1, std::vector<uint32_t>& out) const;
    // Reduces the depth image on the GPU into every pyramid level and reads back the levels from
    // `firstLevel` (>= 1) up: out[k] is level firstLevel + k. False with `error` on a GL error.
    bool reduceAndRead(int firstLevel, std::vector<std::vector<float>>& out, std::string& error);
    // The depth image as a seed for the frame's own depth buffer (depth_seed.h), `margin` behind.
    [[nodiscard]] DepthSeed seed(float margin) const {
        return {depthTexture_, width_, height_, DepthSeed::Format::Float, margin};
    }

private:
    // The uniforms of a program that draws leaves (depthProgram_ or queryProgram_).
    struct LeafUniforms {
        int32_t viewProjection = -1, model = -1, drawItem = -1;
    };
    class SavedTargetState;
    void destroyTargets();
    // glReadPixels of [x0, x1] x [y0, y1] of the pass's framebuffer into `out`, caller state kept.
    void readPixels(int x0, int y0, int x1, int y1, uint32_t format, uint32_t type, void* out) const;
    void bindTarget(const glm::mat4& viewProjection);  // begin() without the clear
    void bindLeafProgram(const ShaderProgram& program, const LeafUniforms& uniforms);
    std::unique_ptr<SavedTargetState> saved_;  // between begin() and end()
    glm::mat4 viewProjection_{1.0f};
    uint32_t lastTransform_ = 0;
    const Scene* scene_ = nullptr;
    const SceneGpu* gpu_ = nullptr;
    bool indirect_ = false;  // built for gpu_'s indirect records (and the VFC_INDIRECT program)
    bool itemIds_ = false;   // DepthAndItemIds: an R32UI colour attachment beside the depth
    IndirectSubmitter submitter_;
    ShaderProgram depthProgram_, queryProgram_, reduceProgram_;
    LeafUniforms depthUniforms_, queryUniforms_, bound_;  // bound_: the program drawing leaves now
    int32_t uDepthMargin_ = -1, uSource_ = -1, uSourceSize_ = -1;
    uint32_t depthTexture_ = 0, idTexture_ = 0, depthFbo_ = 0, emptyVao_ = 0;
    struct Level {
        int width, height;
        uint32_t texture, fbo;
    };
    std::vector<Level> levels_;  // pyramid levels 1, 2, ... (level 0 is the depth texture)
    int width_ = 0, height_ = 0;
};

}  // namespace vfc
