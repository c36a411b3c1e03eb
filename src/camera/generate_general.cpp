// `general` navigation: walk the route through the scene while looking around, so that every
// step both translates and rotates (no TR coherency possible; the paper's common case).
#include <cmath>
#include <numbers>

#include "camera/generator_support.h"
#include "camera/orientation.h"

namespace vfc::gen {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The angle equal to `a` modulo 2 pi that is closest to `near`.
double unwrapNear(double a, double near) {
    const double twoPi = 2 * std::numbers::pi;
    return a - twoPi * std::round((a - near) / twoPi);
}

}  // namespace

CameraPath generateGeneral(const PathRequest& r) {
    SplitMix64 rng(r.seed ^ 0x67656E6572616Cull);  // "general": different kinds, different streams
    const SceneFrame s = sceneFrame(r);
    const std::vector<glm::dvec3> route = walkRoute(s, r, rng, 0.0);
    const size_t n = route.size();

    // Heading along the route, unwrapped so that it never jumps by 2 pi.
    std::vector<double> heading(n);
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec3 d = route[i + 1 < n ? i + 1 : i] - route[i > 0 ? i - 1 : i];
        heading[i] = yawTowards(d);
        if (i > 0) heading[i] = unwrapNear(heading[i], heading[i - 1]);
    }

    // Looking around: yaw and pitch swing a quarter period apart, so that at every instant at
    // least one of them is turning. A non-integer number of cycles keeps even a 2-frame path
    // turning.
    const double cycles = 0.75 + static_cast<double>(n - 1) / 180.0;  // about one look every 6 s
    const double yawAmp = rng.uniform(15, 30) * kDeg, pitchAmp = rng.uniform(5, 10) * kDeg;
    const double phase = rng.uniform(0, 2 * std::numbers::pi);
    const double basePitch = -4 * kDeg;  // eyes slightly down, as when walking
    const auto lookYaw = [&](double u) {
        return yawAmp * std::sin(2 * std::numbers::pi * cycles * u + phase);
    };
    const auto lookPitch = [&](double u) {
        return basePitch + pitchAmp * std::cos(2 * std::numbers::pi * cycles * u + phase);
    };

    // From a start viewpoint, blend its heading and pitch into the route's.
    double yawOffset = 0, pitchOffset = 0;
    if (r.start) {
        const YawPitch start = yawPitchOf(r.start->orientation);
        yawOffset = unwrapNear(start.yaw, heading[0] + lookYaw(0)) - (heading[0] + lookYaw(0));
        pitchOffset = start.pitch - lookPitch(0);
    }

    CameraPath path;
    path.keys.reserve(n);
    for (size_t i = 0; i < n; ++i) {
        const double u = static_cast<double>(i) / static_cast<double>(n - 1);
        const double keep = 1.0 - startBlend(u);
        const double yaw = heading[i] + lookYaw(u) + yawOffset * keep;
        const double pitch = lookPitch(u) + pitchOffset * keep;
        path.keys.push_back(frameAt(i, CameraPose{route[i], orientationFromYawPitch(yaw, pitch)}));
    }
    return path;
}

}  // namespace vfc::gen
