#pragma once
// The per-draw data of the batched submission (docs/drawing.md), laid out as the std430 storage
// blocks of shaders/scene.vert.glsl and shaders/item_id.vert.glsl declare it: uploaded once per
// scene, read by the vertex shader through the draw-item index each instance carries. The values are
// those the per-leaf path sets as uniforms (the same model and normal matrices, the same colours),
// so both paths compute bit-identical vertices and fragments.

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "vfc/scene/scene.h"

namespace vfc {

struct TransformRecord {
    glm::mat4 model;      // local -> world
    glm::vec4 normal[3];  // the inverse transpose of model's upper 3x3: std430 pads a mat3's columns to vec4
};
struct MaterialRecord {
    glm::vec4 baseColor;      // linear
    uint32_t hasTexture = 0;  // 1 when the material samples its texture
    uint32_t pad[3] = {};
};
struct DrawRecord {
    uint32_t transform, material;
};
static_assert(sizeof(TransformRecord) == 112 && sizeof(MaterialRecord) == 32 && sizeof(DrawRecord) == 8,
              "the sizes the shaders' std430 blocks have");

// The normal matrix both paths use: computed once on the CPU, never in a shader.
[[nodiscard]] glm::mat3 normalMatrix(const glm::mat4& model);

[[nodiscard]] TransformRecord transformRecord(const glm::mat4& model);
[[nodiscard]] std::vector<TransformRecord> transformRecords(const Scene& scene);
[[nodiscard]] std::vector<MaterialRecord> materialRecords(const Scene& scene);
[[nodiscard]] std::vector<DrawRecord> drawRecords(const Scene& scene);

}  // namespace vfc
