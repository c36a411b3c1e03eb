#pragma once
// Internal to the path generators: the scene measurements, speed profiles and route they share.

#include <vector>

#include "camera/camera_path.h"
#include "camera/path_generator.h"
#include "math/splitmix64.h"

namespace vfc::gen {

// What the generators need to know about the scene's bounds.
struct SceneFrame {
    glm::dvec3 min{0.0}, max{0.0}, center{0.0};  // bounds, grown to a minimum size when degenerate
    int longAxis = 0;                            // 0 (x) or 2 (z): the longer horizontal axis
    int crossAxis = 2;                           // the other horizontal axis
    double length = 1.0, width = 1.0;            // extents along those axes
    double eyeY = 0.0;                           // eye height above the floor (bounds' min y)
    // The box a walking camera stays in: inset from the walls, around eye height; grown to hold
    // the start position so that "room" is never negative.
    glm::dvec3 walkMin{0.0}, walkMax{0.0};
};
[[nodiscard]] SceneFrame sceneFrame(const PathRequest& r);

// Keyframe i of a generated path.
[[nodiscard]] inline Keyframe frameAt(size_t i, const CameraPose& pose) {
    return Keyframe{static_cast<double>(i) * kGeneratedFrameTime, pose, std::nullopt};
}

// `steps` (>= 1) positive amounts summing to `total` with a smoothstep ease-in/ease-out, so that
// speed rises from and falls back to zero: motion stays smooth across segment boundaries.
[[nodiscard]] std::vector<double> easedSteps(double total, int steps);

// Frames a motion of `amount` at `rate` per second takes (at least 3, so it can ease in and out).
[[nodiscard]] int framesFor(double amount, double rate);

// How far one can go from p along unit direction d and stay inside [lo, hi] (0 when leaving at
// once).
[[nodiscard]] double roomAlong(const glm::dvec3& p, const glm::dvec3& d, const glm::dvec3& lo,
                               const glm::dvec3& hi);

// The walking route of the general and translation paths: `frames` positions, evenly spaced by
// arc length, from one end of the long axis to the other at eye height with a gentle weave
// (and, when verticalAmplitude > 0, a bob of that fraction of the eye height). Starts exactly at
// the request's start position when there is one and blends onto the route.
[[nodiscard]] std::vector<glm::dvec3> walkRoute(const SceneFrame& s, const PathRequest& r,
                                                SplitMix64& rng, double verticalAmplitude);

// The weight, rising smoothly from 0 at s = 0 to 1 at s = 0.3, with which a path that started at
// the given viewpoint has blended onto its own route.
[[nodiscard]] double startBlend(double s);

// Where the standing kinds (rotation, random) begin: the start viewpoint's position and heading,
// level; without one, the middle of the scene at eye height facing a random way.
[[nodiscard]] CameraPose standingStart(const PathRequest& r, const SceneFrame& s, SplitMix64& rng);

// Builds a path one frame at a time from pure motions, each eased in and out, stopping when the
// path has its frame count (a motion cut short keeps its speed profile, so it stays smooth).
class PathBuilder {
public:
    PathBuilder(const CameraPose& start, int frames);

    [[nodiscard]] bool full() const { return path_.keys.size() >= frames_; }
    [[nodiscard]] const CameraPose& pose() const { return pose_; }
    // Rotation about one camera-local axis: orientation = orientation * angleAxis(step, axis),
    // position copied unchanged (bit-identical).
    void rotateLocal(const glm::dvec3& localAxis, double angle, double rate);
    // Translation along a world direction (unit) by `distance` at `speed`; orientation unchanged.
    void translate(const glm::dvec3& direction, double distance, double speed);
    // `count` frames of the same pose.
    void pause(int count);
    // Appends an arbitrary next pose (combined motion).
    void push(const CameraPose& pose);
    [[nodiscard]] CameraPath take() { return std::move(path_); }

private:
    CameraPath path_;
    size_t frames_;
    CameraPose pose_;
};

// Per-kind generators (one file each).
[[nodiscard]] CameraPath generateGeneral(const PathRequest& r);
[[nodiscard]] CameraPath generateRandom(const PathRequest& r);
[[nodiscard]] CameraPath generateRotation(const PathRequest& r);
[[nodiscard]] CameraPath generateTranslation(const PathRequest& r);

}  // namespace vfc::gen
