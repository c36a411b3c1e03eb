#pragma once
// Decodes glTF mesh primitives into indexed triangle lists of Scene vertices, checking
// everything about a primitive that tinygltf does not: attribute references, types and equal
// counts, index format and range (including the forbidden primitive-restart value).
// Mode 4 (triangles) only; other modes are skipped with a warning.

#include "vfc/math/bounds.h"
#include "vfc/scene/scene.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace vfc {

struct DecodedPrimitive {
    std::vector<Vertex> vertices;   // mesh-local space
    std::vector<uint32_t> indices;  // triangle list, every index < vertices.size()
    int material = -1;              // glTF material index, -1 for the default material
};

struct DecodedMesh {
    std::vector<DecodedPrimitive> primitives;  // drawable primitives only (skipped ones absent)
    uint32_t skippedPrimitives = 0;
};

// Decodes every mesh of the model, used by a node or not, so that corrupt data anywhere is found
// (as the validator does). Requires validateModel() to have passed. Missing normals are computed
// (area-weighted, which is flat shading for non-indexed triangles); triangles with a non-finite
// position are dropped with a warning.
[[nodiscard]] std::optional<std::string> decodeMeshes(const tinygltf::Model& model, std::vector<DecodedMesh>& out,
                                                      std::vector<std::string>& warnings);

}  // namespace vfc
