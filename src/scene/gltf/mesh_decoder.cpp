#include "scene/gltf/mesh_decoder.h"

#include "scene/gltf/accessor_view.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vfc {
namespace {

using std::to_string;

bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// The accessor behind attribute `name`, checked for type; nothing when absent.
std::optional<std::string> attribute(const tinygltf::Model& model, const tinygltf::Primitive& prim, const char* name,
                                     std::initializer_list<int> types, AccessorView& view, bool& present) {
    present = false;
    const auto it = prim.attributes.find(name);
    if (it == prim.attributes.end()) return std::nullopt;
    if (auto err = makeAccessorView(model, it->second, view)) return std::string(name) + ": " + *err;
    const int type = model.accessors[static_cast<size_t>(it->second)].type;
    if (std::find(types.begin(), types.end(), type) == types.end())
        return std::string(name) + " accessor " + to_string(it->second) + " has type " + accessorTypeName(type);
    present = true;
    return std::nullopt;
}

std::optional<std::string> readTriangleIndices(const tinygltf::Model& model, const tinygltf::Primitive& prim,
                                               uint32_t vertexCount, std::vector<uint32_t>& indices) {
    if (prim.indices < 0) {
        indices.resize(vertexCount);
        for (uint32_t i = 0; i < vertexCount; ++i) indices[i] = i;
        return std::nullopt;
    }
    AccessorView view;
    if (auto err = makeAccessorView(model, prim.indices, view)) return "indices: " + *err;
    const auto& a = model.accessors[static_cast<size_t>(prim.indices)];
    const bool intType = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                         a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                         a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    if (a.type != TINYGLTF_TYPE_SCALAR || !intType || a.normalized)
        return "indices accessor " + to_string(prim.indices) + " has the invalid format {" + accessorTypeName(a.type) +
               ", " + componentTypeName(a.componentType) + "}";
    readIndices(view, indices);
    const uint32_t restart = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 0xFFu
                             : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 0xFFFFu
                                                                                         : 0xFFFFFFFFu;
    for (size_t i = 0; i < indices.size(); ++i) {
        if (indices[i] == restart)
            return "index " + to_string(i) + " is the primitive restart value " + to_string(restart);
        if (indices[i] >= vertexCount)
            return "index " + to_string(i) + " has value " + to_string(indices[i]) + ", greater than the last vertex " +
                   to_string(vertexCount - 1);
    }
    return std::nullopt;
}

// Area-weighted vertex normals: the cross product's length is twice the triangle's area.
void computeNormals(DecodedPrimitive& p) {
    std::vector<glm::vec3> sum(p.vertices.size(), glm::vec3(0.0f));
    for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
        const uint32_t a = p.indices[t], b = p.indices[t + 1], c = p.indices[t + 2];
        const glm::vec3 n = glm::cross(p.vertices[b].position - p.vertices[a].position,
                                       p.vertices[c].position - p.vertices[a].position);
        sum[a] += n;
        sum[b] += n;
        sum[c] += n;
    }
    for (size_t i = 0; i < sum.size(); ++i) {
        const float len = glm::length(sum[i]);
        p.vertices[i].normal = len > 0 && std::isfinite(len) ? sum[i] / len : glm::vec3(0, 0, 1);
    }
}

// Drops triangles that touch a non-finite position: no volume could contain them.
size_t dropNonFiniteTriangles(DecodedPrimitive& p) {
    size_t kept = 0;
    for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
        const uint32_t* tri = &p.indices[t];
        if (!finite(p.vertices[tri[0]].position) || !finite(p.vertices[tri[1]].position) ||
            !finite(p.vertices[tri[2]].position))
            continue;
        for (int k = 0; k < 3; ++k) p.indices[kept + k] = tri[k];
        kept += 3;
    }
    const size_t dropped = (p.indices.size() - kept) / 3;
    p.indices.resize(kept);
    return dropped;
}

std::optional<std::string> decodePrimitive(const tinygltf::Model& model, const tinygltf::Primitive& prim,
                                           const std::string& name, std::optional<DecodedPrimitive>& out,
                                           std::vector<std::string>& warnings) {
    for (const auto& [attr, index] : prim.attributes)
        if (index < 0 || static_cast<size_t>(index) >= model.accessors.size())
            return attr + ": unresolved reference to accessor " + to_string(index);
    if (prim.indices != -1 && (prim.indices < 0 || static_cast<size_t>(prim.indices) >= model.accessors.size()))
        return "unresolved reference to indices accessor " + to_string(prim.indices);
    if (prim.material != -1 && (prim.material < 0 || static_cast<size_t>(prim.material) >= model.materials.size()))
        return "unresolved reference to material " + to_string(prim.material);
    // All attributes of a primitive describe the same vertices.
    size_t count = std::numeric_limits<size_t>::max();
    for (const auto& [attr, index] : prim.attributes) {
        const size_t c = model.accessors[static_cast<size_t>(index)].count;
        if (count != std::numeric_limits<size_t>::max() && c != count)
            return "attribute accessors have unequal counts (" + to_string(count) + " and " + to_string(c) + " for " +
                   attr + ")";
        count = c;
    }
    const int mode = prim.mode == -1 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES) {
        warnings.push_back(name + ": mode " + to_string(mode) + " is not a triangle list; skipped");
        return std::nullopt;
    }
    AccessorView pos, nrm, uv;
    bool hasPos = false, hasNormal = false, hasUv = false;
    if (auto err = attribute(model, prim, "POSITION", {TINYGLTF_TYPE_VEC3}, pos, hasPos)) return err;
    if (auto err = attribute(model, prim, "NORMAL", {TINYGLTF_TYPE_VEC3}, nrm, hasNormal)) return err;
    if (auto err = attribute(model, prim, "TEXCOORD_0", {TINYGLTF_TYPE_VEC2}, uv, hasUv)) return err;
    if (!hasPos) {
        warnings.push_back(name + ": no POSITION attribute; skipped");
        return std::nullopt;
    }
    const auto& posAccessor = model.accessors[static_cast<size_t>(prim.attributes.at("POSITION"))];
    if (posAccessor.minValues.empty() || posAccessor.maxValues.empty())
        warnings.push_back(name + ": POSITION accessor has no min/max (bounds are computed from the data)");

    DecodedPrimitive p;
    p.material = prim.material;
    std::vector<float> values;
    readFloats(pos, 3, values);
    p.vertices.resize(pos.count);
    for (size_t i = 0; i < p.vertices.size(); ++i)
        p.vertices[i].position = glm::vec3(values[3 * i], values[3 * i + 1], values[3 * i + 2]);
    if (hasUv) {
        readFloats(uv, 2, values);
        for (size_t i = 0; i < p.vertices.size(); ++i) p.vertices[i].uv = glm::vec2(values[2 * i], values[2 * i + 1]);
    }
    if (auto err = readTriangleIndices(model, prim, pos.count, p.indices)) return *err;
    if (p.indices.size() % 3 != 0) {
        warnings.push_back(name + ": " + to_string(p.indices.size()) + " indices is not a multiple of 3; the rest is ignored");
        p.indices.resize(p.indices.size() / 3 * 3);
    }
    if (const size_t dropped = dropNonFiniteTriangles(p))
        warnings.push_back(name + ": dropped " + to_string(dropped) + " triangles with non-finite positions");
    if (hasNormal) {
        readFloats(nrm, 3, values);
        for (size_t i = 0; i < p.vertices.size(); ++i) {
            const glm::vec3 n(values[3 * i], values[3 * i + 1], values[3 * i + 2]);
            const float len = glm::length(n);
            p.vertices[i].normal = len > 0 && std::isfinite(len) ? n / len : glm::vec3(0, 0, 1);
        }
    } else {
        computeNormals(p);
    }
    out = std::move(p);
    return std::nullopt;
}

}  // namespace

std::optional<std::string> decodeMeshes(const tinygltf::Model& model, std::vector<DecodedMesh>& out,
                                        std::vector<std::string>& warnings) {
    out.assign(model.meshes.size(), DecodedMesh{});
    for (size_t m = 0; m < model.meshes.size(); ++m) {
        const auto& mesh = model.meshes[m];
        if (mesh.primitives.empty()) return "mesh " + to_string(m) + " has no primitives";
        for (size_t p = 0; p < mesh.primitives.size(); ++p) {
            const std::string name = "mesh " + to_string(m) + " primitive " + to_string(p);
            std::optional<DecodedPrimitive> decoded;
            if (auto err = decodePrimitive(model, mesh.primitives[p], name, decoded, warnings)) return name + ": " + *err;
            if (decoded)
                out[m].primitives.push_back(std::move(*decoded));
            else
                ++out[m].skippedPrimitives;
        }
    }
    return std::nullopt;
}

}  // namespace vfc
