#pragma once
// Eigenvectors of a symmetric 3x3 matrix by cyclic Jacobi rotations (double precision).

#include <glm/glm.hpp>

namespace vfc {

// Returns an orthonormal, right-handed basis of eigenvectors as the matrix's columns. A degenerate
// (e.g. all-zero) matrix yields the identity.
[[nodiscard]] glm::dmat3 symmetricEigenvectors(const glm::dmat3& a);

}  // namespace vfc
