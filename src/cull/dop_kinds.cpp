// The per-frame decomposition of a plane normal onto three k-DOP slab directions (dop_kinds.h).
// Each case writes n exactly (in real arithmetic) as a combination with non-negative weights of
// directions that carry n's signs, i.e. the corner of the direction set whose cone holds n.
#include "cull/dop_kinds.h"

namespace vfc {
namespace {

float signOf(float v) { return v >= 0.0f ? 1.0f : -1.0f; }

}  // namespace

void Dop14Axes::decompose(const glm::vec3& n, uint8_t axis[3], float coef[3]) {
    const glm::vec3 a = glm::abs(n);
    const float s[3] = {signOf(n.x), signOf(n.y), signOf(n.z)};
    // The cube diagonal with n's signs is s.x * (1, s.x s.y, s.x s.z): axes 3..6 in kAxes.
    const uint8_t diagonal = static_cast<uint8_t>(3 + (s[0] * s[1] < 0 ? 2 : 0) + (s[0] * s[2] < 0 ? 1 : 0));
    const int least = a.x <= a.y && a.x <= a.z ? 0 : (a.y <= a.z ? 1 : 2);
    const float m = a[least];
    // n = m (s.x, s.y, s.z) + sum over the other two axes j of (|n_j| - m) s_j e_j.
    axis[0] = diagonal;
    coef[0] = m * s[0];
    int k = 1;
    for (int j = 0; j < 3; ++j)
        if (j != least) {
            axis[k] = static_cast<uint8_t>(j);
            coef[k] = (a[j] - m) * s[j];
            ++k;
        }
}

void Dop18Axes::decompose(const glm::vec3& n, uint8_t axis[3], float coef[3]) {
    const glm::vec3 a = glm::abs(n);
    const float sx = signOf(n.x), sy = signOf(n.y), sz = signOf(n.z);
    // The face diagonals with n's signs: (s.x, s.y, 0) = s.x * axis xy, (s.x, 0, s.z) = s.x * axis
    // xz, (0, s.y, s.z) = s.y * axis yz.
    const uint8_t xy = sx * sy > 0 ? 3 : 4, xz = sx * sz > 0 ? 5 : 6, yz = sy * sz > 0 ? 7 : 8;
    if (a.x >= a.y + a.z) {  // near the x axis: e_x and the two diagonals beside it
        axis[0] = 0, coef[0] = (a.x - a.y - a.z) * sx;
        axis[1] = xy, coef[1] = a.y * sx;
        axis[2] = xz, coef[2] = a.z * sx;
    } else if (a.y >= a.x + a.z) {
        axis[0] = 1, coef[0] = (a.y - a.x - a.z) * sy;
        axis[1] = xy, coef[1] = a.x * sx;
        axis[2] = yz, coef[2] = a.z * sy;
    } else if (a.z >= a.x + a.y) {
        axis[0] = 2, coef[0] = (a.z - a.x - a.y) * sz;
        axis[1] = xz, coef[1] = a.x * sx;
        axis[2] = yz, coef[2] = a.y * sy;
    } else {  // the middle triangle of the three diagonals
        axis[0] = xy, coef[0] = 0.5f * (a.x + a.y - a.z) * sx;
        axis[1] = xz, coef[1] = 0.5f * (a.x - a.y + a.z) * sx;
        axis[2] = yz, coef[2] = 0.5f * (-a.x + a.y + a.z) * sy;
    }
}

}  // namespace vfc
