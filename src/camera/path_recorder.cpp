#include "camera/path_recorder.h"

#include <algorithm>
#include <cmath>

#include "camera/path_sampling.h"

namespace vfc {

void PathRecorder::record(double time, const CameraPose& pose, std::optional<double> fovY) {
    if (path_.keys.empty()) firstTime_ = time;
    const double t = time - firstTime_;
    if (!path_.keys.empty() && !(t > path_.keys.back().t)) return;
    path_.keys.push_back(Keyframe{t, pose, fovY});
}

void PathPlayer::update(double dt) {
    if (paused && !(clock_ == PlayClock::KeyframePerFrame && key_ < 0)) return;
    if (clock_ == PlayClock::RealTime)
        time_ += dt;
    else
        ++key_;
}

Keyframe PathPlayer::current() const {
    if (clock_ == PlayClock::KeyframePerFrame) {
        const long long n = static_cast<long long>(path_.keys.size());
        const long long k = key_ < 0 ? 0 : loop_ ? key_ % n : std::min(key_, n - 1);
        return path_.keys[static_cast<size_t>(k)];
    }
    const double duration = path_.duration();
    double t = time_;
    if (loop_ && duration > 0) t = std::fmod(t, duration);
    return samplePathAt(path_, path_.startTime() + t);
}

bool PathPlayer::finished() const {
    if (loop_) return false;
    // The last keyframe is on show: like a real-time player clamped at the end.
    if (clock_ == PlayClock::KeyframePerFrame) return key_ >= static_cast<long long>(path_.keys.size()) - 1;
    return time_ > path_.duration();
}

double PathPlayer::time() const {
    if (clock_ == PlayClock::RealTime) return time_;
    return current().t - path_.startTime();
}

}  // namespace vfc
