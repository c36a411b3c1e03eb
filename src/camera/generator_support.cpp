#include "camera/generator_support.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "camera/orientation.h"

namespace vfc::gen {
namespace {

double smoothstep(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
}

}  // namespace

SceneFrame sceneFrame(const PathRequest& r) {
    SceneFrame s;
    s.min = r.sceneMin;
    s.max = r.sceneMax;
    // A degenerate box (a single model at a point, a flat floor) still needs room to move in:
    // every axis gets at least a hundredth of the largest extent, and at least one unit. Height
    // grows upward only: the bottom of the box is the floor.
    const glm::dvec3 extent = s.max - s.min;
    const double minExtent = std::max(1.0, 0.01 * std::max({extent.x, extent.y, extent.z}));
    for (int a = 0; a < 3; ++a) {
        if (extent[a] >= minExtent) continue;
        if (a == 1) {
            s.max.y = s.min.y + minExtent;
        } else {
            const double mid = 0.5 * (s.min[a] + s.max[a]);
            s.min[a] = mid - 0.5 * minExtent;
            s.max[a] = mid + 0.5 * minExtent;
        }
    }
    s.center = 0.5 * (s.min + s.max);
    const glm::dvec3 e = s.max - s.min;
    s.longAxis = e.x >= e.z ? 0 : 2;
    s.crossAxis = 2 - s.longAxis;
    s.length = e[s.longAxis];
    s.width = e[s.crossAxis];
    // A person's eye height in a building-sized scene; lower in small or flat scenes so that the
    // camera stays inside the box.
    const double eyeHeight = std::min(1.7, 0.35 * std::max(e.y, 0.1 * s.length));
    s.eyeY = s.min.y + eyeHeight;

    s.walkMin = s.min;
    s.walkMax = s.max;
    for (int a : {0, 2}) {
        s.walkMin[a] = s.min[a] + 0.1 * e[a];
        s.walkMax[a] = s.max[a] - 0.1 * e[a];
    }
    s.walkMin.y = s.min.y + 0.5 * eyeHeight;
    s.walkMax.y = std::min(s.max.y, s.min.y + 1.5 * eyeHeight);
    if (r.start) {
        s.walkMin = glm::min(s.walkMin, r.start->position);
        s.walkMax = glm::max(s.walkMax, r.start->position);
    }
    return s;
}

std::vector<double> easedSteps(double total, int steps) {
    std::vector<double> out(static_cast<size_t>(std::max(steps, 1)));
    const double n = static_cast<double>(out.size());
    for (size_t k = 0; k < out.size(); ++k)
        out[k] = total * (smoothstep(static_cast<double>(k + 1) / n) -
                          smoothstep(static_cast<double>(k) / n));
    return out;
}

int framesFor(double amount, double rate) {
    return std::max(
        3, static_cast<int>(std::lround(std::fabs(amount) / (rate * kGeneratedFrameTime))));
}

double roomAlong(const glm::dvec3& p, const glm::dvec3& d, const glm::dvec3& lo,
                 const glm::dvec3& hi) {
    double tExit = INFINITY;
    for (int a = 0; a < 3; ++a) {
        if (d[a] > 1e-12)
            tExit = std::min(tExit, (hi[a] - p[a]) / d[a]);
        else if (d[a] < -1e-12)
            tExit = std::min(tExit, (lo[a] - p[a]) / d[a]);
        else if (p[a] < lo[a] || p[a] > hi[a])
            return 0.0;  // moving parallel to a slab it is outside of
    }
    return std::max(0.0, tExit);
}

double startBlend(double s) {
    return smoothstep(s / 0.3);
}

CameraPose standingStart(const PathRequest& r, const SceneFrame& s, SplitMix64& rng) {
    CameraPose start;
    if (r.start) {
        start.position = r.start->position;
        start.orientation = orientationFromYawPitch(yawPitchOf(r.start->orientation).yaw, 0.0);
    } else {
        start.position = glm::dvec3(s.center.x, s.eyeY, s.center.z);
        start.orientation =
            orientationFromYawPitch(rng.uniform(-std::numbers::pi, std::numbers::pi), 0.0);
    }
    return start;
}

std::vector<glm::dvec3> walkRoute(const SceneFrame& s, const PathRequest& r, SplitMix64& rng,
                                  double verticalAmplitude) {
    const int la = s.longAxis, ca = s.crossAxis;
    const double endLo = s.min[la] + 0.05 * s.length, endHi = s.max[la] - 0.05 * s.length;
    glm::dvec3 begin = s.center;
    begin.y = s.eyeY;
    begin[la] = endLo;
    if (r.start) begin = r.start->position;
    // Go to the end of the long axis farther from the start.
    const double endLong =
        std::fabs(endHi - begin[la]) >= std::fabs(endLo - begin[la]) ? endHi : endLo;

    const double f1 = rng.uniform(0.8, 1.8), f2 = rng.uniform(2.2, 3.5), fy = rng.uniform(1.0, 3.0);
    const double p1 = rng.uniform(0, 2 * std::numbers::pi),
                 p2 = rng.uniform(0, 2 * std::numbers::pi);
    const double py = rng.uniform(0, 2 * std::numbers::pi);
    const double weave = 0.3 * 0.5 * s.width;
    const double twoPi = 2 * std::numbers::pi;

    // Dense polyline of the route curve, then frames at equal arc length along it.
    const auto routeAt = [&](double u) {
        glm::dvec3 p;
        const double b = startBlend(u);
        const double envelope = std::sin(std::numbers::pi * u);  // no weave at either end
        p[la] = begin[la] + (endLong - begin[la]) * u;
        p[ca] = begin[ca] + (s.center[ca] - begin[ca]) * b +
                weave * envelope *
                    (0.65 * std::sin(twoPi * f1 * u + p1) + 0.35 * std::sin(twoPi * f2 * u + p2));
        p.y = begin.y + (s.eyeY - begin.y) * b +
              verticalAmplitude * (s.eyeY - s.min.y) * envelope * std::sin(twoPi * fy * u + py);
        return p;
    };
    const size_t frames = static_cast<size_t>(r.frames);
    const size_t dense = std::max<size_t>(1024, 16 * frames);
    std::vector<glm::dvec3> curve(dense + 1);
    std::vector<double> along(dense + 1, 0.0);
    for (size_t i = 0; i <= dense; ++i) {
        curve[i] = i == 0 ? begin : routeAt(static_cast<double>(i) / static_cast<double>(dense));
        if (i > 0) along[i] = along[i - 1] + glm::length(curve[i] - curve[i - 1]);
    }
    std::vector<glm::dvec3> out(frames);
    size_t seg = 0;
    for (size_t i = 0; i < frames; ++i) {
        const double target =
            along.back() * static_cast<double>(i) / static_cast<double>(frames - 1);
        while (seg + 1 < dense && along[seg + 1] < target) ++seg;
        const double len = along[seg + 1] - along[seg];
        const double u = len > 0 ? std::clamp((target - along[seg]) / len, 0.0, 1.0) : 0.0;
        out[i] = i == 0            ? begin
                 : i + 1 == frames ? curve[dense]
                                   : curve[seg] + (curve[seg + 1] - curve[seg]) * u;
    }
    return out;
}

}  // namespace vfc::gen

namespace vfc::gen {

PathBuilder::PathBuilder(const CameraPose& start, int frames)
    : frames_(static_cast<size_t>(frames)), pose_(start) {
    path_.keys.reserve(frames_);
    path_.keys.push_back(frameAt(0, pose_));
}

void PathBuilder::push(const CameraPose& pose) {
    if (full()) return;
    pose_ = pose;
    path_.keys.push_back(frameAt(path_.keys.size(), pose_));
}

void PathBuilder::rotateLocal(const glm::dvec3& localAxis, double angle, double rate) {
    for (double step : easedSteps(angle, framesFor(angle, rate))) {
        if (full()) return;
        CameraPose next = pose_;
        // Composed in double on the right (the camera's own frame); renormalizing scales all four
        // components alike, so the off-axis part stays at rounding level (~1e-17).
        next.orientation = glm::normalize(pose_.orientation * glm::angleAxis(step, localAxis));
        push(next);
    }
}

void PathBuilder::translate(const glm::dvec3& direction, double distance, double speed) {
    for (double step : easedSteps(distance, framesFor(distance, speed))) {
        if (full()) return;
        CameraPose next = pose_;
        next.position += direction * step;
        push(next);
    }
}

void PathBuilder::pause(int count) {
    for (int i = 0; i < count && !full(); ++i) push(pose_);
}

}  // namespace vfc::gen
