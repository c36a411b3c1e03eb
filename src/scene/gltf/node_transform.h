#pragma once
// A glTF node's local transform (its matrix, or T * R * S), in double precision so that deep
// hierarchies accumulate little rounding.

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

namespace tinygltf {
class Node;
}

namespace vfc {

// Why the node's transform properties are unusable (wrong array lengths, non-finite values), or
// nothing. Fatal problems only.
[[nodiscard]] std::optional<std::string> nodeTransformError(const tinygltf::Node& node);

// The local matrix. A matrix whose last row is not (0 0 0 1) is not an affine TRS (glTF requires
// one): it is warned about and made affine, since culling volumes assume affine transforms. A
// non-unit rotation quaternion is normalised.
[[nodiscard]] glm::dmat4 nodeLocalMatrix(const tinygltf::Node& node, int index, std::vector<std::string>& warnings);

}  // namespace vfc
