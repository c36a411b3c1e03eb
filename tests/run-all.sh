#!/usr/bin/env bash
# Builds vfcview twice (optimized, and with AddressSanitizer + UBSan) and runs the whole test
# suite in both trees, then the libFuzzer targets in a third (clang) tree, through the presets of
# CMakePresets.json (configure, build, test). Long soaks and sweeps carry the ctest label "soak"
# and are left out here; run them on purpose with: ctest --test-dir build -L soak
set -euo pipefail
cd "$(dirname "$0")/.."
export CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}
export CTEST_PARALLEL_LEVEL=${CTEST_PARALLEL_LEVEL:-$(nproc)}

cmake --workflow --preset release

# A headless capture of a generated path through the default scene, as CI jobs use vfcview; its
# per-frame timings and summary are kept in out/ci/.
mkdir -p out/ci
build/vfcview gen-path general --scene factory --frames 120 --seed 1 -o out/ci/factory-general.csv
build/vfcview factory --headless --camera-path out/ci/factory-general.csv --resolution 640x360 \
    --culler none --culler vfc-aabb:pc,np --culler simd-aabb \
    --timings out/ci/factory-timings.csv --summary out/ci/factory-summary.json

# The sanitizer tree skips the benchmarks (timing under ASan means nothing) and runs 10^5
# random pairs per culler instead of 10^6 (every code path, under the sanitizers).
cmake --workflow --preset asan

# The fuzz tree (clang, libFuzzer, ASan + UBSan) builds only the fuzz targets and runs each for a
# minute (VFC_FUZZ_SECONDS); longer runs on purpose: docs/testing.md "Fuzzing".
cmake --workflow --preset fuzz
