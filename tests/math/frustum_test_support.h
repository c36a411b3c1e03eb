#pragma once
// A frustum for tests that need one and cannot go on without it.

#include "vfc/math/frustum.h"

#include <stdexcept>

namespace vfc::test {

// The frustum of a pose and projection that must form one.
inline Frustum mustMakeFrustum(const CameraPose& pose, const Projection& proj, float coordinateBound = 100.0f) {
    Frustum f;
    if (const auto err = makeFrustum(pose, proj, coordinateBound, f)) throw std::runtime_error(*err);
    return f;
}

}  // namespace vfc::test
