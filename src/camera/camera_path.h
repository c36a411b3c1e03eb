#pragma once
// A camera path: timed keyframes of camera-to-world poses, as recorded in the viewer, read from a
// file, or made by a generator. The one in-memory form every path source and consumer shares.

#include <optional>
#include <string>
#include <vector>

#include "vfc/math/camera_pose.h"

namespace vfc {

struct Keyframe {
    double t = 0.0;              // seconds
    CameraPose pose;             // camera-to-world, glTF convention (looks down -Z, +Y up)
    std::optional<double> fovY;  // full vertical field of view in radians; none: keep the viewer's
    friend bool operator==(const Keyframe&, const Keyframe&) = default;
};

struct CameraPath {
    std::vector<Keyframe> keys;

    [[nodiscard]] bool empty() const { return keys.empty(); }
    [[nodiscard]] double startTime() const { return keys.empty() ? 0.0 : keys.front().t; }
    [[nodiscard]] double endTime() const { return keys.empty() ? 0.0 : keys.back().t; }
    [[nodiscard]] double duration() const { return endTime() - startTime(); }
    friend bool operator==(const CameraPath&, const CameraPath&) = default;
};

// Why `k` cannot follow a keyframe at time `previousT` in a path that starts at `firstT` (both
// empty for the first keyframe): non-finite values, a zero-length quaternion, a non-positive or
// non-finite fov, a time that does not increase, a time so far from the first that the path's
// duration is not a finite number (the sampling divides by it). Nothing when it is fine. The
// readers and the writer share these rules, so that whatever is written can be read back.
[[nodiscard]] std::optional<std::string> keyframeError(const Keyframe& k, std::optional<double> previousT,
                                                       std::optional<double> firstT = std::nullopt);

// Why `k` cannot follow `previous`: a step between their positions too long to be a finite number
// (1e308 to -1e308), which the sampling between them would turn into infinities.
[[nodiscard]] std::optional<std::string> stepError(const Keyframe& previous, const Keyframe& k);

// The first problem of the whole path ("keyframe 3: time does not increase"), including "no
// keyframes"; nothing when the path is valid.
[[nodiscard]] std::optional<std::string> pathError(const CameraPath& path);

// Unit-length orientation. Quaternions already unit to within rounding are returned bit for bit,
// so that reading a written path gives back the same bits and poses that were bit-identical stay
// bit-identical (TR coherency relies on both); others are normalized, however long (a quaternion
// of 1e200 components is a direction like any other).
[[nodiscard]] glm::dquat unitOrientation(const glm::dquat& q);

}  // namespace vfc
