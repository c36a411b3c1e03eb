#pragma once
// Helpers shared by the culling benchmarks: deterministic frusta and volumes, culler creation.

#include "vfc/cull/registry.h"
#include "vfc/math/frustum.h"
#include "math/splitmix64.h"
#include "vfc/scene/hierarchy_builder.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace vfc::bench {

using Rng = SplitMix64;

inline std::unique_ptr<Culler> createOrThrow(const std::string& spec) {
    std::string error;
    auto c = createCuller(spec, error);
    if (!c) throw std::runtime_error(error);
    return c;
}

inline Frustum makeOrThrow(const CameraPose& pose, const Projection& p, float bound) {
    Frustum f;
    if (auto e = makeFrustum(pose, p, bound, f)) throw std::runtime_error(*e);
    return f;
}

}  // namespace vfc::bench
