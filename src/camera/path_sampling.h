#pragma once
// Sampling camera paths at fixed steps, so that every culler (and every run) sees identical
// poses, and resampling hand-recorded paths whose speed is uneven.
//
// Guarantees that TR coherency depends on: between two keyframes with bit-identical positions
// every sample has that position bit for bit; likewise for orientations; and a sample whose time
// equals a keyframe's (to within 1e-9 s relative) is that keyframe exactly.

#include <cstdint>

#include "camera/camera_path.h"

namespace vfc {

enum class PositionInterpolation : uint8_t {
    Linear,
    CatmullRom,  // through the keyframes, C1 (time-parameterized tangents); smoother for sparse
                 // keys
};

// The pose at time t (clamped to the path's time range). Orientation: shortest-arc slerp;
// fov_y: linear when both neighbours have one, else the one that has it. Requires a non-empty path.
[[nodiscard]] Keyframe samplePathAt(
    const CameraPath& path, double t,
    PositionInterpolation interpolation = PositionInterpolation::Linear);

// `frameCount` (>= 1) frames evenly spaced in time from the first keyframe to the last, both
// included. A path of one keyframe (or frameCount 1) gives copies of the first keyframe.
[[nodiscard]] CameraPath samplePath(
    const CameraPath& path, int frameCount,
    PositionInterpolation interpolation = PositionInterpolation::Linear);

// Frames at t0, t0 + step, ... up to the last keyframe's time (included when the duration is a
// whole number of steps, to within rounding). step > 0.
[[nodiscard]] CameraPath samplePathByStep(
    const CameraPath& path, double step,
    PositionInterpolation interpolation = PositionInterpolation::Linear);

// `frameCount` (>= 2) frames evenly spaced in time over the path's duration, placed at equal
// distances along it, so that a path recorded with uneven speed plays back at constant speed.
// Distance counts positional arc length plus `lengthPerRadian` times the turned angle: with the
// default 0, turning on the spot and pauses take no time (they collapse); pass a length (e.g.
// the distance one would walk while turning one radian) to keep turns in place smooth. A path
// with no length at all is sampled evenly in time instead.
[[nodiscard]] CameraPath resampleByArcLength(const CameraPath& path, int frameCount,
                                             double lengthPerRadian = 0.0);

}  // namespace vfc
