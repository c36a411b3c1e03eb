#include "draw/draw_records.h"

#include <glm/mat3x3.hpp>

namespace vfc {

glm::mat3 normalMatrix(const glm::mat4& model) {
    return glm::transpose(glm::inverse(glm::mat3(model)));
}

TransformRecord transformRecord(const glm::mat4& model) {
    TransformRecord r;
    const glm::mat3 n = normalMatrix(model);
    r.model = model;
    for (int c = 0; c < 3; ++c) r.normal[c] = glm::vec4(n[c], 0.0f);
    return r;
}

std::vector<TransformRecord> transformRecords(const Scene& scene) {
    std::vector<TransformRecord> out(scene.transforms.size());
    for (size_t i = 0; i < out.size(); ++i) out[i] = transformRecord(scene.transforms[i]);
    return out;
}

std::vector<MaterialRecord> materialRecords(const Scene& scene) {
    std::vector<MaterialRecord> out(scene.materials.size());
    for (size_t i = 0; i < out.size(); ++i) {
        out[i].baseColor = scene.materials[i].baseColor;
        out[i].hasTexture = scene.materials[i].texture >= 0 ? 1u : 0u;
    }
    return out;
}

std::vector<DrawRecord> drawRecords(const Scene& scene) {
    std::vector<DrawRecord> out(scene.drawItems.size());
    for (size_t i = 0; i < out.size(); ++i) out[i] = {scene.drawItems[i].transform, scene.drawItems[i].material};
    return out;
}

}  // namespace vfc
