#pragma once
// Recording a camera path in the viewer (R) and playing one back (P, Space pauses).

#include "camera/camera_path.h"

#include <cstdint>

namespace vfc {

// Appends one keyframe per frame. Times are stored relative to the first recorded frame, and a
// frame whose time does not advance (a repeated timestamp) is skipped, so the result is always
// a valid path once it has a keyframe.
class PathRecorder {
public:
    void start() { path_.keys.clear(); }
    void record(double time, const CameraPose& pose, std::optional<double> fovY = std::nullopt);
    [[nodiscard]] const CameraPath& path() const { return path_; }

private:
    CameraPath path_;
    double firstTime_ = 0.0;
};

// How a played path advances: with the wall clock, or by one keyframe per rendered frame (the
// poses a headless capture of the path renders, bit for bit, whatever the frame rate).
enum class PlayClock : uint8_t { RealTime, KeyframePerFrame };

// Plays a path: the pose at the current play time, which advances with update() unless paused;
// with `loop`, time wraps to the start at the end.
class PathPlayer {
public:
    PathPlayer() = default;
    PathPlayer(CameraPath path, bool loop, PlayClock clock = PlayClock::RealTime)
        : path_(std::move(path)), loop_(loop), clock_(clock) {}

    // One frame: `dt` seconds of real time, or the next keyframe. The first update of a
    // keyframe player shows the first keyframe.
    void update(double dt);
    void restart() { time_ = 0.0, key_ = -1; }
    // The keyframe at the current play time; requires a non-empty path.
    [[nodiscard]] Keyframe current() const;
    // True once a non-looping player has passed the end.
    [[nodiscard]] bool finished() const;
    [[nodiscard]] double time() const;  // seconds since the path's start
    [[nodiscard]] const CameraPath& path() const { return path_; }

    bool paused = false;

private:
    CameraPath path_;
    bool loop_ = false;
    PlayClock clock_ = PlayClock::RealTime;
    double time_ = 0.0;
    long long key_ = -1;  // KeyframePerFrame: keyframes shown so far minus one
};

}  // namespace vfc
