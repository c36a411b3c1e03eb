#pragma once
// The scene generators' float draws on top of SplitMix64. The built-in scenes must be identical on
// every platform for a given seed, so no std:: distributions (their output is
// implementation-defined) are used anywhere in the generators.

#include "math/splitmix64.h"

#include <cstdint>

namespace vfc {

class Rng {
public:
    explicit Rng(uint64_t seed) : engine_(seed) {}

    uint64_t next() { return engine_.next(); }
    // Uniform in [0, 1) from the top 24 bits: exactly representable as a float.
    float unit() { return static_cast<float>(next() >> 40) * (1.0f / 16777216.0f); }
    float uniform(float lo, float hi) { return lo + (hi - lo) * unit(); }
    // Uniform integer in [0, n); the tiny modulo bias is irrelevant for scene layout.
    uint32_t below(uint32_t n) { return n == 0 ? 0 : static_cast<uint32_t>(next() % n); }
    bool chance(float p) { return unit() < p; }
    // A generator for a sub-task whose draws do not shift the parent's sequence.
    Rng fork() { return Rng(next()); }

private:
    SplitMix64 engine_;
};

}  // namespace vfc
