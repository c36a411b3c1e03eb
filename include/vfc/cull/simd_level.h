#pragma once
// Which instruction set the wide and flat cullers run on. The default build targets baseline
// x86-64 (SSE2) so that the binary runs on every Debian amd64 machine; AVX2 kernels are compiled
// for that target alone and chosen at run time when the CPU has it (docs/culling.md "Wide
// hierarchies and the flat batch"). Every SIMD kernel has a scalar twin with the same arithmetic in the same order,
// so all levels return identical visible sets.
//
// The level a culler uses is fixed when it binds a hierarchy: the detected level, capped by
// VFC_SIMD=scalar|sse2|avx2 in the environment or by setSimdLevelCap (for tests and for
// comparing the kernels in one run).

#include <cstdint>
#include <optional>
#include <string_view>

namespace vfc {

enum class SimdLevel : uint8_t { Scalar = 0, Sse2 = 1, Avx2 = 2 };

[[nodiscard]] std::string_view simdLevelName(SimdLevel level);  // "scalar", "sse2", "avx2"
[[nodiscard]] std::optional<SimdLevel> parseSimdLevel(std::string_view name);

// What this CPU (and this build) can run.
[[nodiscard]] SimdLevel detectedSimdLevel();
// min(detected, cap); the cap starts as VFC_SIMD (an unknown value is ignored) or unlimited.
[[nodiscard]] SimdLevel activeSimdLevel();
void setSimdLevelCap(std::optional<SimdLevel> cap);

}  // namespace vfc
