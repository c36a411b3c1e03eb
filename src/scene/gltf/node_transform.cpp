#include "scene/gltf/node_transform.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace vfc {

glm::dmat4 nodeLocalMatrix(const GltfNodes& nodes, size_t index, std::vector<std::string>& warnings) {
    const GltfNodeTransform t = nodes.transformOf(index);
    auto warn = [&](const char* what) { warnings.push_back("node " + std::to_string(index) + ": " + what); };
    if (!t.matrix.empty()) {
        glm::dmat4 m;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m[c][r] = t.matrix[static_cast<size_t>(c * 4 + r)];  // column-major
        if (m[0][3] != 0 || m[1][3] != 0 || m[2][3] != 0 || m[3][3] != 1) {
            warn("matrix is not decomposable to TRS (last row is not 0 0 0 1); made affine");
            m[0][3] = m[1][3] = m[2][3] = 0;
            m[3][3] = 1;
        }
        if (!(t.translation.empty() && t.rotation.empty() && t.scale.empty()))
            warn("has both matrix and TRS properties; the matrix is used");
        return m;
    }
    glm::dmat4 m(1.0);
    if (!t.translation.empty()) m = glm::translate(m, glm::dvec3(t.translation[0], t.translation[1], t.translation[2]));
    if (!t.rotation.empty()) {
        glm::dquat q(t.rotation[3], t.rotation[0], t.rotation[1], t.rotation[2]);  // glTF stores x y z w
        const double len = glm::length(q);
        if (!(len > 0)) {
            warn("rotation quaternion is zero; ignored");
        } else {
            if (std::fabs(len - 1.0) > 1e-3) warn("rotation quaternion is not unit; normalised");
            m = m * glm::mat4_cast(q / len);
        }
    }
    if (!t.scale.empty()) m = glm::scale(m, glm::dvec3(t.scale[0], t.scale[1], t.scale[2]));
    return m;
}

}  // namespace vfc
