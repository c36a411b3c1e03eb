#include "gl/scene_gpu.h"

#include "draw/draw_records.h"
#include "gl/gl_loader.h"

#include <cstddef>

namespace vfc {

std::string validateSceneGeometry(const Scene& scene) {
    for (size_t i = 0; i < scene.drawItems.size(); ++i) {
        const DrawItem& d = scene.drawItems[i];
        const std::string item = "draw item " + std::to_string(i);
        if (uint64_t{d.firstIndex} + d.indexCount > scene.indices.size()) return item + ": index range out of bounds";
        if (d.indexCount % 3 != 0) return item + ": index count is not a multiple of 3";
        for (uint32_t k = d.firstIndex; k < d.firstIndex + d.indexCount; ++k)
            if (uint64_t{d.baseVertex} + scene.indices[k] >= scene.vertices.size())
                return item + ": vertex index out of bounds";
        if (d.material >= scene.materials.size()) return item + ": material out of range";
        if (d.transform >= scene.transforms.size()) return item + ": transform out of range";
        const int32_t tex = scene.materials[d.material].texture;
        if (tex >= 0 && static_cast<size_t>(tex) >= scene.textures.size()) return item + ": texture out of range";
    }
    for (const SceneHierarchy* h : {&scene.authored, &scene.rebuilt}) {
        if (h->bvh.nodeCount() == 0) continue;
        const char* which = h == &scene.authored ? "authored hierarchy" : "rebuilt hierarchy";
        if (h->leafDrawBegin.size() != size_t{h->bvh.leafCount()} + 1 || h->leafDrawBegin.front() != 0 ||
            h->leafDrawBegin.back() != h->leafDrawItems.size())
            return std::string(which) + ": leafDrawBegin does not match its leaves and leafDrawItems";
        for (size_t l = 0; l + 1 < h->leafDrawBegin.size(); ++l)
            if (h->leafDrawBegin[l] > h->leafDrawBegin[l + 1]) return std::string(which) + ": leafDrawBegin decreases";
        for (uint32_t item : h->leafDrawItems)
            if (item >= scene.drawItems.size()) return std::string(which) + ": draw item out of range";
    }
    for (const Texture& t : scene.textures)
        if (t.rgba.size() != size_t{t.width} * t.height * 4) return "texture '" + t.name + "': pixel data has the wrong size";
    return {};
}

SceneGpu::~SceneGpu() { destroy(); }

void SceneGpu::destroy() {
    if (!textures_.empty()) glDeleteTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
    textures_.clear();
    if (ibo_) glDeleteBuffers(1, &ibo_);
    if (vbo_) glDeleteBuffers(1, &vbo_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
    if (indirectVao_) glDeleteVertexArrays(1, &indirectVao_);
    for (uint32_t& b : records_) {
        if (b) glDeleteBuffers(1, &b);
        b = 0;
    }
    vao_ = vbo_ = ibo_ = indirectVao_ = 0;
    bufferBytes_ = 0;
    transforms_.clear();
}

namespace {

// The vertex layout both vertex arrays share: position, normal, uv from the bound array buffer.
void setVertexAttributes() {
    const auto stride = static_cast<GLsizei>(sizeof(Vertex));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(Vertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(Vertex, uv)));
}

// The draw-item index: attribute 3, one per instance, from binding point 3 (glVertexAttribPointer
// has tied bindings 0-2 to attributes 0-2). The buffer is bound per draw by bindIndirect.
constexpr GLuint kDrawItemAttribute = 3, kDrawItemBinding = 3;

template <class T>
GLuint storageBuffer(const std::vector<T>& records, uint64_t& bytes) {
    GLuint b = 0;
    glGenBuffers(1, &b);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, b);
    // An empty block is still bound: give it one zeroed record.
    const std::vector<T> one(1);
    const auto& data = records.empty() ? one : records;
    glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(T)), data.data(),
                 GL_STATIC_DRAW);
    bytes += data.size() * sizeof(T);
    return b;
}

}  // namespace

void SceneGpu::updateTransforms(const std::vector<glm::mat4>& transforms, std::span<const uint32_t> changed) {
    if (!hasIndirectRecords()) {
        for (const uint32_t i : changed) transforms_[i] = {transforms[i], normalMatrix(transforms[i])};
        return;
    }
    // One upload per run of consecutive indices (a robot's six transforms are one run).
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, records_[1]);
    for (size_t k = 0; k < changed.size();) {
        size_t end = k + 1;
        while (end < changed.size() && changed[end] == changed[end - 1] + 1) ++end;
        recordScratch_.clear();
        for (size_t j = k; j < end; ++j) recordScratch_.push_back(transformRecord(transforms[changed[j]]));
        glBufferSubData(GL_SHADER_STORAGE_BUFFER, static_cast<GLintptr>(changed[k] * sizeof(TransformRecord)),
                        static_cast<GLsizeiptr>(recordScratch_.size() * sizeof(TransformRecord)), recordScratch_.data());
        k = end;
    }
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
}

void SceneGpu::uploadRecords(const Scene& scene) {
    records_[0] = storageBuffer(drawRecords(scene), bufferBytes_);
    records_[1] = storageBuffer(transformRecords(scene), bufferBytes_);
    records_[2] = storageBuffer(materialRecords(scene), bufferBytes_);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    glGenVertexArrays(1, &indirectVao_);
    glBindVertexArray(indirectVao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
    setVertexAttributes();
    glEnableVertexAttribArray(kDrawItemAttribute);
    glVertexAttribIFormat(kDrawItemAttribute, 1, GL_UNSIGNED_INT, 0);
    glVertexAttribBinding(kDrawItemAttribute, kDrawItemBinding);
    glVertexBindingDivisor(kDrawItemBinding, 1);
    glBindVertexArray(0);
}

bool SceneGpu::upload(const Scene& scene, SubmitMode mode, std::string& error) {
    error = validateSceneGeometry(scene);
    if (!error.empty()) {
        error = "scene '" + scene.name + "': " + error;
        return false;
    }
    destroy();
    // Errors left by earlier GL work (a previous frame's panels) are not this upload's.
    while (glGetError() != GL_NO_ERROR) {
    }
    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    glGenBuffers(1, &vbo_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(scene.vertices.size() * sizeof(Vertex)),
                 scene.vertices.data(), GL_STATIC_DRAW);
    glGenBuffers(1, &ibo_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(scene.indices.size() * sizeof(uint32_t)),
                 scene.indices.data(), GL_STATIC_DRAW);
    setVertexAttributes();
    glBindVertexArray(0);
    bufferBytes_ = scene.vertices.size() * sizeof(Vertex) + scene.indices.size() * sizeof(uint32_t);

    textures_.resize(scene.textures.size());
    if (!textures_.empty()) glGenTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
    for (size_t i = 0; i < scene.textures.size(); ++i) {
        const Texture& t = scene.textures[i];
        glBindTexture(GL_TEXTURE_2D, textures_[i]);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        bufferBytes_ += t.rgba.size();
        glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, static_cast<GLsizei>(t.width), static_cast<GLsizei>(t.height), 0,
                     GL_RGBA, GL_UNSIGNED_BYTE, t.rgba.data());
        glGenerateMipmap(GL_TEXTURE_2D);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    }
    glBindTexture(GL_TEXTURE_2D, 0);

    mode_ = mode == SubmitMode::Auto ? SubmitMode::PerLeaf : mode;
    if (hasIndirectRecords()) {
        uploadRecords(scene);
    } else {
        transforms_.reserve(scene.transforms.size());
        for (const glm::mat4& m : scene.transforms) transforms_.push_back({m, normalMatrix(m)});
    }
    if (glGetError() != GL_NO_ERROR) {
        error = "scene '" + scene.name + "': uploading the geometry failed (out of GPU memory?)";
        destroy();
        return false;
    }
    return true;
}

void SceneGpu::bind() const { glBindVertexArray(vao_); }

void SceneGpu::bindIndirect(uint32_t instanceBuffer, size_t offset) const {
    glBindVertexArray(indirectVao_);
    glBindVertexBuffer(kDrawItemBinding, instanceBuffer, static_cast<GLintptr>(offset), sizeof(uint32_t));
    for (GLuint i = 0; i < 3; ++i) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, i, records_[i]);
}

void SceneGpu::draw(const DrawItem& d) const {
    glDrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(d.indexCount), GL_UNSIGNED_INT,
                             reinterpret_cast<const void*>(uintptr_t{d.firstIndex} * sizeof(uint32_t)),
                             static_cast<GLint>(d.baseVertex));
}

}  // namespace vfc
