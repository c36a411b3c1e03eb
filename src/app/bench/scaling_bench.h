#pragma once
// `vfcview bench --scaling`: the cullers on generated scenes from a thousand to ten million
// leaves (scene/builtin_scenes.h's makeScalingScene), along one fixed walk with one fixed far
// plane, so that only the scene grows: what each culler costs per frame, per visited node, in
// memory and in build time as the hierarchy grows (docs/benchmarks.md, "Scaling").

#include "app/bench/bench_runner.h"
#include "scene/builtin_scenes.h"
#include "vfc/math/camera_pose.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace vfc {

// 10^7 leaves with every culler bound is about 20 GB of the project's 24 GiB machine: the largest
// size the study takes.
inline constexpr uint64_t kScalingMaxLeaves = 10'000'000;
// The walk: along x through the centre, 1 km long at eye height, whatever the scene's size; the
// far plane at 2 km, so that a large scene's visible part stops growing and what keeps growing is
// only the part a culler has to reject.
inline constexpr double kScalingWalkHalfLength = 500.0;
inline constexpr double kScalingFarDistance = 2000.0;

// One family at one size: the scene's build and every culler's measurements (bench_runner.h).
struct ScalingPoint {
    ScalingFamily family = ScalingFamily::City;
    uint64_t requestedLeaves = 0;
    double sceneMillis = 0;   // generating the scene and its hierarchy
    int64_t sceneBytes = 0;   // heap the scene holds (geometry, draw items, hierarchy)
    BenchCell cell;           // cell.leaves is what the family grew to (the city grows in whole blocks)
    int groups = 1;           // the cullers were bound this many groups at a time (memory)
};

// Above this many nodes the cullers are bound a few at a time: all of them at once would hold about
// 20 GB at 10^7 leaves. Each group is interleaved within itself and holds simd-aabb, so that every
// culler is also measured against one common reference in its own rounds.
inline constexpr uint32_t kScalingGroupedAboveNodes = 4'000'000;
inline constexpr size_t kScalingGroupSize = 6;
inline constexpr const char* kScalingReference = "simd-aabb";

// What --scaling runs when --cullers does not say: every registered culler, the paper's cullers
// with all four of their optimizations.
[[nodiscard]] std::vector<std::string> defaultScalingSpecs();

// 60° vertical fov, 16:9, near 0.1, far kScalingFarDistance.
[[nodiscard]] Projection scalingProjection();

// Generates the scene and measures every spec on it (interleaved rounds, as measureCell), in groups
// above `groupedAboveNodes` hierarchy nodes. Returns an error line when the walk's frusta cannot
// be formed.
[[nodiscard]] std::optional<std::string> measureScalingPoint(ScalingFamily family, uint64_t leaves, uint64_t seed,
                                                             int frames, int repeats,
                                                             const std::vector<std::string>& specs,
                                                             ScalingPoint& out,
                                                             uint32_t groupedAboveNodes = kScalingGroupedAboveNodes);

}  // namespace vfc
