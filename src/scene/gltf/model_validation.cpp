#include "scene/gltf/model_validation.h"

#include "scene/gltf/accessor_view.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <regex>

namespace vfc {
namespace {

using std::to_string;

bool validIndex(int i, size_t size) { return i >= 0 && static_cast<size_t>(i) < size; }

std::optional<std::string> checkAsset(const tinygltf::Model& m) {
    static const std::regex kVersion(R"(^([0-9]+)\.([0-9]+)$)");
    std::smatch match;
    if (!std::regex_match(m.asset.version, match, kVersion))
        return "asset version '" + m.asset.version + "' is not of the form MAJOR.MINOR";
    if (match[1] != "2") return "glTF version " + m.asset.version + " is not supported (only 2.x)";
    if (!m.asset.minVersion.empty()) {
        if (!std::regex_match(m.asset.minVersion, match, kVersion))
            return "asset minVersion '" + m.asset.minVersion + "' is not of the form MAJOR.MINOR";
        if (match[1] != "2" || match[2] != "0")
            return "the file requires glTF " + m.asset.minVersion + "; only 2.0 is supported";
    }
    return std::nullopt;
}

std::optional<std::string> checkExtensions(const tinygltf::Model& m, std::vector<std::string>& warnings) {
    const auto& supported = supportedRequiredExtensions();
    for (const auto& ext : m.extensionsRequired) {
        if (std::find(supported.begin(), supported.end(), ext) == supported.end())
            return "requires extension " + ext + ", which vfcview does not support";
        if (std::find(m.extensionsUsed.begin(), m.extensionsUsed.end(), ext) == m.extensionsUsed.end())
            warnings.push_back("extension " + ext + " is required but not listed in extensionsUsed");
    }
    return std::nullopt;
}

std::optional<std::string> checkBufferViews(const tinygltf::Model& m) {
    for (size_t i = 0; i < m.bufferViews.size(); ++i) {
        const auto& bv = m.bufferViews[i];
        const std::string name = "bufferView " + to_string(i);
        std::span<const uint8_t> bytes;
        if (auto err = bufferViewBytes(m, static_cast<int>(i), bytes)) return err;
        if (bv.byteLength < 1) return name + ": byteLength must be at least 1";
        if (bv.byteStride != 0 && (bv.byteStride < 4 || bv.byteStride > 252 || bv.byteStride % 4 != 0))
            return name + ": byteStride " + to_string(bv.byteStride) + " is not a multiple of 4 in 4..252";
        if (bv.byteStride > bv.byteLength)
            return name + ": byteStride (" + to_string(bv.byteStride) + ") is greater than byteLength (" +
                   to_string(bv.byteLength) + ")";
    }
    return std::nullopt;
}

// Declared min/max must match the data (the validator's ACCESSOR_MIN/MAX_MISMATCH) and floats
// must be finite: both are warnings, the data stays usable (non-finite positions are dropped
// where meshes are decoded).
void checkFloatValues(const tinygltf::Model& m, int index, const AccessorView& v, std::vector<std::string>& warnings) {
    const auto& a = m.accessors[static_cast<size_t>(index)];
    if (v.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || v.isMatrix) return;
    std::vector<float> values;
    readFloats(v, v.components, values);
    const std::string name = "accessor " + to_string(index);
    const auto bad = std::find_if(values.begin(), values.end(), [](float x) { return !std::isfinite(x); });
    if (bad != values.end()) {
        warnings.push_back(name + ": element " + to_string((bad - values.begin()) / v.components) +
                           " is not finite (" + to_string(*bad) + ")");
        return;
    }
    const auto n = static_cast<size_t>(v.components);
    if (a.minValues.empty() && a.maxValues.empty()) return;
    if ((!a.minValues.empty() && a.minValues.size() != n) || (!a.maxValues.empty() && a.maxValues.size() != n)) {
        warnings.push_back(name + ": min/max have the wrong number of components");
        return;
    }
    for (size_t c = 0; c < n; ++c) {
        float lo = values[c], hi = values[c];
        for (size_t e = c; e < values.size(); e += n) {
            lo = std::min(lo, values[e]);
            hi = std::max(hi, values[e]);
        }
        // Declared bounds are stored as doubles but describe float data: compare in float.
        if ((!a.minValues.empty() && static_cast<float>(a.minValues[c]) != lo) ||
            (!a.maxValues.empty() && static_cast<float>(a.maxValues[c]) != hi)) {
            warnings.push_back(name + ": declared min/max do not match the data (component " + to_string(c) +
                               " is in [" + to_string(lo) + ", " + to_string(hi) + "])");
            return;
        }
    }
}

std::optional<std::string> checkAccessors(const tinygltf::Model& m, std::vector<std::string>& warnings) {
    for (size_t i = 0; i < m.accessors.size(); ++i) {
        AccessorView view;
        if (auto err = makeAccessorView(m, static_cast<int>(i), view)) return err;
        const auto& s = m.accessors[i].sparse;
        if (s.isSparse)
            for (int bv : {s.indices.bufferView, s.values.bufferView})
                if (m.bufferViews[static_cast<size_t>(bv)].byteStride != 0)
                    warnings.push_back("accessor " + to_string(i) + ": sparse data bufferView " + to_string(bv) +
                                       " has a byteStride (ignored, sparse data is tightly packed)");
        checkFloatValues(m, static_cast<int>(i), view, warnings);
    }
    return std::nullopt;
}

std::optional<std::string> checkNodes(const tinygltf::Model& m, const GltfNodes& nodes) {
    const size_t n = nodes.size();
    std::vector<int32_t> parent(n, -1);
    for (size_t i = 0; i < n; ++i) {
        const GltfNode& node = nodes.nodes[i];
        auto name = [&] { return "node " + to_string(i); };
        if (node.mesh != -1 && !validIndex(node.mesh, m.meshes.size()))
            return name() + ": unresolved reference to mesh " + to_string(node.mesh);
        if (node.camera != -1 && !validIndex(node.camera, m.cameras.size()))
            return name() + ": unresolved reference to camera " + to_string(node.camera);
        for (int c : nodes.childrenOf(i)) {
            if (!validIndex(c, n)) return name() + ": unresolved reference to child node " + to_string(c);
            if (static_cast<size_t>(c) == i) return name() + " is part of a node loop (it is its own child)";
            if (parent[static_cast<size_t>(c)] != -1)
                return "node " + to_string(c) + " has several parents (nodes " +
                       to_string(parent[static_cast<size_t>(c)]) + " and " + to_string(i) + ")";
            parent[static_cast<size_t>(c)] = static_cast<int32_t>(i);
        }
    }
    // With one parent per node, a loop is a cycle of parent links. Colour: 0 unvisited, 1 on the
    // current walk, 2 known to reach a root.
    std::vector<uint8_t> colour(n, 0);
    for (size_t start = 0; start < n; ++start) {
        std::vector<size_t> walk;
        for (size_t i = start; colour[i] != 2;) {
            if (colour[i] == 1) return "node " + to_string(i) + " is part of a node loop";
            colour[i] = 1;
            walk.push_back(i);
            if (parent[i] < 0) break;
            i = static_cast<size_t>(parent[i]);
        }
        for (size_t w : walk) colour[w] = 2;
    }
    return std::nullopt;
}

std::optional<std::string> checkScenes(const tinygltf::Model& m, const GltfNodes& nodes) {
    for (size_t s = 0; s < m.scenes.size(); ++s)
        for (int node : m.scenes[s].nodes)
            if (!validIndex(node, nodes.size()))
                return "scene " + to_string(s) + ": unresolved reference to node " + to_string(node);
    if (m.defaultScene != -1 && !validIndex(m.defaultScene, m.scenes.size()))
        return "unresolved reference to default scene " + to_string(m.defaultScene);
    return std::nullopt;
}

std::optional<std::string> checkMaterialsAndTextures(const tinygltf::Model& m) {
    for (size_t i = 0; i < m.materials.size(); ++i) {
        const int t = m.materials[i].pbrMetallicRoughness.baseColorTexture.index;
        if (t != -1 && !validIndex(t, m.textures.size()))
            return "material " + to_string(i) + ": unresolved reference to texture " + to_string(t);
    }
    for (size_t i = 0; i < m.textures.size(); ++i) {
        const auto& t = m.textures[i];
        if (t.source != -1 && !validIndex(t.source, m.images.size()))
            return "texture " + to_string(i) + ": unresolved reference to image " + to_string(t.source);
        if (t.sampler != -1 && !validIndex(t.sampler, m.samplers.size()))
            return "texture " + to_string(i) + ": unresolved reference to sampler " + to_string(t.sampler);
    }
    for (size_t i = 0; i < m.images.size(); ++i)
        if (m.images[i].bufferView != -1 && !validIndex(m.images[i].bufferView, m.bufferViews.size()))
            return "image " + to_string(i) + ": unresolved reference to bufferView " + to_string(m.images[i].bufferView);
    return std::nullopt;
}

}  // namespace

const std::vector<std::string>& supportedRequiredExtensions() {
    // KHR_mesh_quantization: integer/normalized vertex attributes, which the accessor reader
    // decodes. KHR_materials_unlit: shading only.
    static const std::vector<std::string> kSupported = {"KHR_mesh_quantization", "KHR_materials_unlit"};
    return kSupported;
}

std::optional<std::string> checkRequirements(const tinygltf::Model& m, std::vector<std::string>& warnings) {
    if (auto err = checkAsset(m)) return err;
    return checkExtensions(m, warnings);
}

std::optional<std::string> validateModel(const tinygltf::Model& m, const GltfNodes& nodes,
                                         std::vector<std::string>& warnings) {
    if (auto err = checkRequirements(m, warnings)) return err;
    if (auto err = checkBufferViews(m)) return err;
    if (auto err = checkAccessors(m, warnings)) return err;
    if (auto err = checkNodes(m, nodes)) return err;
    if (auto err = checkScenes(m, nodes)) return err;
    if (auto err = checkMaterialsAndTextures(m)) return err;
    return std::nullopt;
}

std::vector<int32_t> nodeParents(const GltfNodes& nodes) {
    std::vector<int32_t> parent(nodes.size(), -1);
    for (size_t i = 0; i < nodes.size(); ++i)
        for (int c : nodes.childrenOf(i))
            if (validIndex(c, nodes.size())) parent[static_cast<size_t>(c)] = static_cast<int32_t>(i);
    return parent;
}

}  // namespace vfc
