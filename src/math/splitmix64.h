#pragma once
// SplitMix64 (Steele, Lea, Flood 2014) and the few distributions vfcview needs, written out here
// because std:: distributions differ between standard libraries and generated paths, scenes and
// test data must be identical everywhere for the same seed.

#include <cstdint>

namespace vfc {

class SplitMix64 {
public:
    explicit SplitMix64(uint64_t seed) : state_(seed) {}

    uint64_t next() {
        uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    // [0, 1) with 53 random bits.
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    // Integer in [0, n), n > 0 (the multiply-shift bias is below 2^-32 for the small n used here).
    uint32_t below(uint32_t n) { return static_cast<uint32_t>(((next() >> 32) * n) >> 32); }
    bool chance(double p) { return uniform() < p; }
    // A magnitude in [lo, hi) with a random sign. (One call, because the order in which the
    // operands of `rng.sign() * rng.uniform()` are evaluated is unspecified and differs between
    // compilers; every draw here is its own statement for the same reason.)
    double signedUniform(double lo, double hi) {
        const double s = (next() >> 63) ? 1.0 : -1.0;
        return s * uniform(lo, hi);
    }

private:
    uint64_t state_;
};

}  // namespace vfc
