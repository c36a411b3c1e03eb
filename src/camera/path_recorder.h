#pragma once
// Recording a camera path in the viewer (R) and playing one back (P, Space pauses).

#include "camera/camera_path.h"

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

// Plays a path in real time: the pose at the current play time, which advances with update()
// unless paused; with `loop`, time wraps to the start at the end.
class PathPlayer {
public:
    PathPlayer() = default;
    PathPlayer(CameraPath path, bool loop) : path_(std::move(path)), loop_(loop) {}

    void update(double dt) {
        if (!paused) time_ += dt;
    }
    void restart() { time_ = 0.0; }
    // The keyframe at the current play time; requires a non-empty path.
    [[nodiscard]] Keyframe current() const;
    // True once a non-looping player has passed the end.
    [[nodiscard]] bool finished() const { return !loop_ && time_ > path_.duration(); }
    [[nodiscard]] double time() const { return time_; }  // seconds since the path's start
    [[nodiscard]] const CameraPath& path() const { return path_; }

    bool paused = false;

private:
    CameraPath path_;
    bool loop_ = false;
    double time_ = 0.0;
};

}  // namespace vfc
