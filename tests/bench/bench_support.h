#pragma once
// Helpers shared by the culling benchmarks: deterministic frusta and volumes, culler creation.

#include "cull/registry.h"
#include "math/frustum.h"
#include "scene/hierarchy_builder.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace vfc::bench {

class Rng {  // splitmix64
public:
    explicit Rng(uint64_t s) : state_(s) {}
    double uniform() {
        uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return double((z ^ (z >> 31)) >> 11) * (1.0 / 9007199254740992.0);
    }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

private:
    uint64_t state_;
};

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
