#pragma once
// Speedups and summary numbers derived from the measurements.

#include "app/bench/bench_runner.h"

#include <string_view>

namespace vfc {

struct Spread {
    double median = 0, min = 0, max = 0;
};

// Median, min and max of a sample (zeros when empty).
[[nodiscard]] Spread spreadOf(const std::vector<double>& v);
// baseline time / variant time, per round (the two ran in the same round), summarized.
[[nodiscard]] Spread speedup(const BenchCell& cell, std::string_view baseline, std::string_view variant);
// Median over rounds of the cull time per frame, in microseconds, with the spread over rounds.
[[nodiscard]] Spread microsPerFrame(const BenchCell& cell, std::string_view spec);

}  // namespace vfc
