#pragma once
// A scene's GPU resources, uploaded once: one vertex buffer and one index buffer for all draw
// items, one texture per scene texture, and per transform the model and normal matrices the
// renderer sets as uniforms.

#include "vfc/scene/scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace vfc {

class SceneGpu {
public:
    SceneGpu() = default;
    SceneGpu(const SceneGpu&) = delete;
    SceneGpu& operator=(const SceneGpu&) = delete;
    ~SceneGpu();

    // Uploads `scene` into the current context. False with `error` set when the scene's data is
    // inconsistent (an index range or reference out of bounds) or the upload fails.
    bool upload(const Scene& scene, std::string& error);
    void bind() const;  // the vertex array (and with it the index buffer)
    // Issues `d`'s triangles from the bound vertex array: the one draw call every pass uses.
    void draw(const DrawItem& d) const;

    struct TransformGpu {
        glm::mat4 model;
        glm::mat3 normal;
    };
    [[nodiscard]] const std::vector<TransformGpu>& transforms() const { return transforms_; }
    [[nodiscard]] uint32_t texture(int32_t index) const {
        return index >= 0 && static_cast<size_t>(index) < textures_.size() ? textures_[static_cast<size_t>(index)] : 0;
    }

private:
    void destroy();
    uint32_t vao_ = 0, vbo_ = 0, ibo_ = 0;
    std::vector<uint32_t> textures_;
    std::vector<TransformGpu> transforms_;
};

// Empty when every draw item's indices, vertices, material, texture and transform references are
// in range, else the first problem.
[[nodiscard]] std::string validateSceneGeometry(const Scene& scene);

}  // namespace vfc
