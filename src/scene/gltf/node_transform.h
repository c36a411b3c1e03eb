#pragma once
// A glTF node's local transform (its matrix, or T * R * S), in double precision so that deep
// hierarchies accumulate little rounding.

#include "scene/gltf/node_table.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace vfc {

// The local matrix of `nodes.nodes[index]`. A matrix whose last row is not (0 0 0 1) is not an
// affine TRS (glTF requires one): it is warned about and made affine, since culling volumes
// assume affine transforms. A non-unit rotation quaternion is normalised. (The reader has
// checked the properties' lengths, and JSON numbers are finite.)
[[nodiscard]] glm::dmat4 nodeLocalMatrix(const GltfNodes& nodes, size_t index, std::vector<std::string>& warnings);

}  // namespace vfc
