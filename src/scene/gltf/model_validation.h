#pragma once
// Checks of a parsed glTF model that tinygltf 2.7 leaves out: asset version, required
// extensions, bufferView and accessor bounds, every cross reference outside meshes (meshes are
// checked where they are decoded), node loops and nodes with several parents. Fatal problems
// are returned; recoverable ones (min/max mismatches, non-finite accessor values, ...) are
// appended to `warnings`.

#include "scene/gltf/node_table.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace vfc {

// Extensions that may be listed in extensionsRequired: we either implement them or they do not
// change the geometry that culling works on.
[[nodiscard]] const std::vector<std::string>& supportedRequiredExtensions();

// The asset version and extensionsRequired alone. tinygltf parses both before anything else, so
// this also explains a load that tinygltf itself failed (e.g. Draco-compressed accessors
// without bufferViews): "requires KHR_draco_mesh_compression" is the reason to report.
[[nodiscard]] std::optional<std::string> checkRequirements(const tinygltf::Model& model,
                                                           std::vector<std::string>& warnings);

// `nodes`: the file's nodes (node_reader.h), which tinygltf's model does not hold.
[[nodiscard]] std::optional<std::string> validateModel(const tinygltf::Model& model, const GltfNodes& nodes,
                                                       std::vector<std::string>& warnings);

// Parent of every node (-1 for roots). Only meaningful once validateModel() has passed, which
// guarantees each node at most one parent and no loops.
[[nodiscard]] std::vector<int32_t> nodeParents(const GltfNodes& nodes);

}  // namespace vfc
