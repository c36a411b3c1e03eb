#include "camera/path_sampling.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "camera/orientation.h"

namespace vfc {
namespace {

bool sameTime(double a, double b) {
    return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(b));
}

// a + (b - a) * u rather than a * (1 - u) + b * u: exactly a when a == b.
glm::dvec3 lerpExact(const glm::dvec3& a, const glm::dvec3& b, double u) {
    return a + (b - a) * u;
}

std::optional<double> lerpFov(const Keyframe& a, const Keyframe& b, double u) {
    if (a.fovY && b.fovY) return *a.fovY + (*b.fovY - *a.fovY) * u;
    return a.fovY ? a.fovY : b.fovY;
}

// Non-uniform Catmull-Rom between keys[i] and keys[i + 1] (Hermite with tangents from the
// neighbours, divided by their time spans; end tangents one-sided).
glm::dvec3 catmullRom(const std::vector<Keyframe>& keys, size_t i, double u) {
    const Keyframe& k1 = keys[i];
    const Keyframe& k2 = keys[i + 1];
    const glm::dvec3 &p1 = k1.pose.position, &p2 = k2.pose.position;
    if (p1 == p2) return p1;  // a stationary span stays stationary (pure rotations, pauses)
    const Keyframe& k0 = i > 0 ? keys[i - 1] : k1;
    const Keyframe& k3 = i + 2 < keys.size() ? keys[i + 2] : k2;
    const double h = k2.t - k1.t;
    const glm::dvec3 m1 = (p2 - k0.pose.position) / (k2.t - k0.t);
    const glm::dvec3 m2 = (k3.pose.position - p1) / (k3.t - k1.t);
    const double u2 = u * u, u3 = u2 * u;
    return (2 * u3 - 3 * u2 + 1) * p1 + (u3 - 2 * u2 + u) * h * m1 + (-2 * u3 + 3 * u2) * p2 +
           (u3 - u2) * h * m2;
}

// Interpolates between keys[i] and keys[i + 1] at parameter u in [0, 1]; `t` is the sample time.
Keyframe between(const std::vector<Keyframe>& keys, size_t i, double u, double t,
                 PositionInterpolation interp) {
    const Keyframe& a = keys[i];
    const Keyframe& b = keys[i + 1];
    Keyframe k;
    k.t = t;
    k.pose.position = interp == PositionInterpolation::CatmullRom
                          ? catmullRom(keys, i, u)
                          : lerpExact(a.pose.position, b.pose.position, u);
    k.pose.orientation = slerpShortest(a.pose.orientation, b.pose.orientation, u);
    k.fovY = lerpFov(a, b, u);
    return k;
}

}  // namespace

Keyframe samplePathAt(const CameraPath& path, double t, PositionInterpolation interpolation) {
    assert(!path.keys.empty());
    const std::vector<Keyframe>& keys = path.keys;
    // First key with time > t; the span is [it - 1, it].
    const auto it = std::upper_bound(keys.begin(), keys.end(), t,
                                     [](double v, const Keyframe& k) { return v < k.t; });
    const size_t hi = static_cast<size_t>(it - keys.begin());
    // Snap to a keyframe hit to within rounding, so that sampling a path at its own keyframe
    // times returns those keyframes bit for bit.
    if (hi > 0 && sameTime(t, keys[hi - 1].t))
        return Keyframe{t, keys[hi - 1].pose, keys[hi - 1].fovY};
    if (hi < keys.size() && sameTime(t, keys[hi].t))
        return Keyframe{t, keys[hi].pose, keys[hi].fovY};
    if (hi == 0) return Keyframe{t, keys.front().pose, keys.front().fovY};
    if (hi == keys.size()) return Keyframe{t, keys.back().pose, keys.back().fovY};
    const size_t i = hi - 1;
    const double u = (t - keys[i].t) / (keys[hi].t - keys[i].t);
    return between(keys, i, u, t, interpolation);
}

CameraPath samplePath(const CameraPath& path, int frameCount, PositionInterpolation interpolation) {
    assert(!path.keys.empty() && frameCount >= 1);
    CameraPath out;
    out.keys.reserve(static_cast<size_t>(frameCount));
    const double t0 = path.startTime(), duration = path.duration();
    for (int i = 0; i < frameCount; ++i) {
        // The last frame is the end time exactly, not t0 + duration * 1 rounded.
        const double t = i == frameCount - 1 && frameCount > 1 ? path.endTime()
                         : frameCount > 1 ? t0 + duration * (double(i) / (frameCount - 1))
                                          : t0;
        out.keys.push_back(samplePathAt(path, t, interpolation));
    }
    return out;
}

CameraPath samplePathByStep(const CameraPath& path, double step,
                            PositionInterpolation interpolation) {
    assert(!path.keys.empty() && step > 0);
    const double steps = path.duration() / step;
    // A duration of 9.9999999 steps is 10 steps that suffered rounding.
    const int frameCount = static_cast<int>(std::floor(steps + 1e-9)) + 1;
    CameraPath out;
    out.keys.reserve(static_cast<size_t>(frameCount));
    for (int i = 0; i < frameCount; ++i)
        out.keys.push_back(samplePathAt(path, path.startTime() + step * i, interpolation));
    return out;
}

CameraPath resampleByArcLength(const CameraPath& path, int frameCount, double lengthPerRadian) {
    assert(!path.keys.empty() && frameCount >= 2);
    const std::vector<Keyframe>& keys = path.keys;
    std::vector<double> along(keys.size(), 0.0);  // cumulative distance at each keyframe
    for (size_t i = 1; i < keys.size(); ++i) {
        const Keyframe &a = keys[i - 1], &b = keys[i];
        double d = glm::length(b.pose.position - a.pose.position);
        if (lengthPerRadian > 0)
            d += lengthPerRadian * rotationAngle(a.pose.orientation, b.pose.orientation);
        along[i] = along[i - 1] + d;
    }
    const double total = along.back();
    if (!(total > 0)) return samplePath(path, frameCount);

    CameraPath out;
    out.keys.reserve(static_cast<size_t>(frameCount));
    const double t0 = path.startTime(), duration = path.duration();
    size_t span = 0;
    for (int i = 0; i < frameCount; ++i) {
        const bool last = i == frameCount - 1;
        const double t = last ? path.endTime() : t0 + duration * (double(i) / (frameCount - 1));
        const double s = last ? total : total * (double(i) / (frameCount - 1));
        // Advance to the span containing s, skipping spans of zero length.
        while (span + 2 < keys.size() && along[span + 1] <= s) ++span;
        if (i == 0) {
            out.keys.push_back(Keyframe{t, keys.front().pose, keys.front().fovY});
            continue;
        }
        if (last) {
            out.keys.push_back(Keyframe{t, keys.back().pose, keys.back().fovY});
            continue;
        }
        const double len = along[span + 1] - along[span];
        const double u = len > 0 ? std::clamp((s - along[span]) / len, 0.0, 1.0) : 1.0;
        out.keys.push_back(between(keys, span, u, t, PositionInterpolation::Linear));
    }
    return out;
}

}  // namespace vfc
