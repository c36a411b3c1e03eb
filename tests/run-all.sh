#!/usr/bin/env bash
# Builds vfcview twice (optimized, and with AddressSanitizer + UBSan) and runs the whole test
# suite in both trees. Long soaks and sweeps carry the ctest label "soak" and are left out here;
# run them on purpose with: ctest --test-dir build -L soak
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j "$jobs" -LE soak

# A headless capture of a generated path through the default scene, as CI jobs use vfcview; its
# per-frame timings and summary are kept in out/ci/.
mkdir -p out/ci
build/vfcview gen-path general --scene factory --frames 120 --seed 1 -o out/ci/factory-general.csv
build/vfcview factory --headless --camera-path out/ci/factory-general.csv --resolution 640x360 \
    --culler none --culler vfc-aabb:pc,np --culler simd-aabb \
    --timings out/ci/factory-timings.csv --summary out/ci/factory-summary.json

# The sanitizer tree skips the benchmarks (timing under ASan means nothing).
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVFC_SANITIZE=ON -DVFC_BUILD_BENCHMARKS=OFF
cmake --build build-asan -j "$jobs"
# The random-pair sweep runs 10^6 pairs per culler in the optimized tree above; here 10^5 suffice
# to exercise every code path under the sanitizers.
VFC_PAIRS_PER_CULLER=100000 ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure -j "$jobs" -LE "soak|nosan"
