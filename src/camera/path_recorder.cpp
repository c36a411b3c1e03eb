#include "camera/path_recorder.h"

#include <cmath>

#include "camera/path_sampling.h"

namespace vfc {

void PathRecorder::record(double time, const CameraPose& pose, std::optional<double> fovY) {
    if (path_.keys.empty()) firstTime_ = time;
    const double t = time - firstTime_;
    if (!path_.keys.empty() && !(t > path_.keys.back().t)) return;
    path_.keys.push_back(Keyframe{t, pose, fovY});
}

Keyframe PathPlayer::current() const {
    const double duration = path_.duration();
    double t = time_;
    if (loop_ && duration > 0) t = std::fmod(t, duration);
    return samplePathAt(path_, path_.startTime() + t);
}

}  // namespace vfc
