#pragma once
// Places decoded meshes by the glTF node tree of the shown scene and builds the Scene's
// geometry buffers, draw items, transforms, viewpoints and both culling hierarchies (the
// layout is described in gltf_importer.h).

#include "scene/gltf/gltf_importer.h"
#include "scene/gltf/mesh_decoder.h"
#include "scene/gltf/node_table.h"

#include <optional>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace vfc {

// Requires validateModel() to have passed and materials to be imported (`defaultMaterial` is
// the Scene material for primitives without one). Consumes the decoded meshes' buffers and the
// file's nodes (emptied once they are placed).
[[nodiscard]] std::optional<std::string> assembleScene(const tinygltf::Model& model, GltfNodes& nodes,
                                                       std::vector<DecodedMesh>& meshes,
                                                       uint32_t defaultMaterial, Scene& out,
                                                       std::vector<std::string>& warnings, GltfImportStats& stats);

}  // namespace vfc
