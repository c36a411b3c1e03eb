#include "scene/gltf/node_transform.h"

#include <tiny_gltf.h>

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace vfc {
namespace {

bool allFinite(const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

}  // namespace

std::optional<std::string> nodeTransformError(const tinygltf::Node& n) {
    struct Property {
        const char* name;
        const std::vector<double>& values;
        size_t size;
    };
    const Property props[] = {{"matrix", n.matrix, 16},
                              {"translation", n.translation, 3},
                              {"rotation", n.rotation, 4},
                              {"scale", n.scale, 3}};
    for (const auto& p : props) {
        if (!p.values.empty() && p.values.size() != p.size)
            return std::string(p.name) + " has " + std::to_string(p.values.size()) + " values, expected " +
                   std::to_string(p.size);
        if (!allFinite(p.values)) return std::string(p.name) + " is not finite";
    }
    return std::nullopt;
}

glm::dmat4 nodeLocalMatrix(const tinygltf::Node& n, int index, std::vector<std::string>& warnings) {
    const std::string name = "node " + std::to_string(index);
    if (n.matrix.size() == 16) {
        glm::dmat4 m;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m[c][r] = n.matrix[static_cast<size_t>(c * 4 + r)];  // column-major
        if (m[0][3] != 0 || m[1][3] != 0 || m[2][3] != 0 || m[3][3] != 1) {
            warnings.push_back(name + ": matrix is not decomposable to TRS (last row is not 0 0 0 1); made affine");
            m[0][3] = m[1][3] = m[2][3] = 0;
            m[3][3] = 1;
        }
        if (!(n.translation.empty() && n.rotation.empty() && n.scale.empty()))
            warnings.push_back(name + ": has both matrix and TRS properties; the matrix is used");
        return m;
    }
    glm::dmat4 m(1.0);
    if (n.translation.size() == 3) m = glm::translate(m, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
    if (n.rotation.size() == 4) {
        glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);  // glTF stores x y z w
        const double len = glm::length(q);
        if (!(len > 0)) {
            warnings.push_back(name + ": rotation quaternion is zero; ignored");
        } else {
            if (std::fabs(len - 1.0) > 1e-3) warnings.push_back(name + ": rotation quaternion is not unit; normalised");
            m = m * glm::mat4_cast(q / len);
        }
    }
    if (n.scale.size() == 3) m = glm::scale(m, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
    return m;
}

}  // namespace vfc
