#pragma once
// A scene's GPU resources, uploaded once: one vertex buffer and one index buffer for all draw
// items, one texture per scene texture, and the per-draw data of the submission it is uploaded for:
// per-leaf, the model and normal matrices the passes set as uniforms (kept on the CPU); indirect and
// gpu, the draw, transform and material records in storage buffers (docs/drawing.md).

#include "draw/draw_records.h"
#include "draw/submit_mode.h"
#include "vfc/scene/scene.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace vfc {

class SceneGpu {
public:
    SceneGpu() = default;
    SceneGpu(const SceneGpu&) = delete;
    SceneGpu& operator=(const SceneGpu&) = delete;
    ~SceneGpu();

    // Uploads `scene` into the current context for `mode` (PerLeaf, Indirect or Gpu, resolved:
    // draw/submit_support.h). False with `error` set when the scene's data is inconsistent (an
    // index range or reference out of bounds) or the upload fails.
    bool upload(const Scene& scene, SubmitMode mode, std::string& error);
    [[nodiscard]] SubmitMode submitMode() const { return mode_; }
    // Indirect or gpu: the records are uploaded and bindIndirect draws with them. Passes that draw
    // CPU leaf sets (an occluder's depth pass) submit indirect then.
    [[nodiscard]] bool hasIndirectRecords() const { return mode_ != SubmitMode::PerLeaf; }
    void bind() const;  // per-leaf: the vertex array (and with it the index buffer)
    // Per-leaf: issues `d`'s triangles from the bound vertex array, the one draw call of that path.
    void draw(const DrawItem& d) const;
    // Indirect or gpu: binds the instanced vertex array, with the draw-item indices read from
    // `instanceBuffer` at `offset`, and the record storage buffers at bindings 0-2.
    void bindIndirect(uint32_t instanceBuffer, size_t offset) const;
    // Objects moved (--animate): the matrices of the transforms `changed` (ascending) are now
    // `transforms`' (all of the scene's), in the CPU copy or the storage buffer.
    void updateTransforms(const std::vector<glm::mat4>& transforms, std::span<const uint32_t> changed);
    // Bytes uploaded: vertices, indices, textures (base level) and per-draw records.
    [[nodiscard]] uint64_t bufferBytes() const { return bufferBytes_; }

    struct TransformGpu {
        glm::mat4 model;
        glm::mat3 normal;
    };
    // Per-leaf only (empty for indirect and gpu, whose matrices live in a storage buffer).
    [[nodiscard]] const std::vector<TransformGpu>& transforms() const { return transforms_; }
    [[nodiscard]] uint32_t texture(int32_t index) const {
        return index >= 0 && static_cast<size_t>(index) < textures_.size() ? textures_[static_cast<size_t>(index)] : 0;
    }

private:
    void destroy();
    void uploadRecords(const Scene& scene);
    SubmitMode mode_ = SubmitMode::PerLeaf;
    uint32_t vao_ = 0, vbo_ = 0, ibo_ = 0;
    uint32_t indirectVao_ = 0, records_[3] = {};  // draw records, transforms, materials
    uint64_t bufferBytes_ = 0;
    std::vector<uint32_t> textures_;
    std::vector<TransformGpu> transforms_;
    std::vector<TransformRecord> recordScratch_;  // updateTransforms' upload of one run
};

// Empty when every draw item's indices, vertices, material, texture and transform references are
// in range, else the first problem.
[[nodiscard]] std::string validateSceneGeometry(const Scene& scene);

}  // namespace vfc
