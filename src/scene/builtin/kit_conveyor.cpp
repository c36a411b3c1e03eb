#include "scene/builtin/factory_kit.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vfc {
namespace {

constexpr float kHalfPi = std::numbers::pi_v<float> * 0.5f;
constexpr float kSegment = 3.0f;  // conveyor section length (m)

// Side silhouette of a saloon body: roof-line height at t in [0, 1] from the rear (t = 0) to the
// front bumper (t = 1), smoothly interpolated between key heights.
float roofLine(float t) {
    static constexpr float kT[] = {0.0f, 0.07f, 0.24f, 0.36f, 0.60f, 0.73f, 0.90f, 1.0f};
    static constexpr float kH[] = {0.78f, 1.00f, 1.05f, 1.42f, 1.45f, 1.04f, 0.95f, 0.72f};
    int i = 0;
    while (i < 6 && t > kT[i + 1]) ++i;
    float u = std::clamp((t - kT[i]) / (kT[i + 1] - kT[i]), 0.0f, 1.0f);
    u = u * u * (3.0f - 2.0f * u);
    return kH[i] + (kH[i + 1] - kH[i]) * u;
}

float bodyHalfWidth(float t) {
    const float e = 2.0f * t - 1.0f;
    return 0.9f * std::sqrt(1.0f - 0.6f * e * e * e * e * e * e);
}

}  // namespace

int32_t FactoryKit::conveyor(int32_t parent, const glm::mat4& place, int segments) {
    const int32_t g = a_.group(parent);
    const int seg = std::max(6, detail_.round / 2);
    const int rollers = detail_.extraParts ? 6 : 3;
    for (int i = 0; i < segments; ++i) {
        const uint32_t xf = a_.transform(place * translation({kSegment * static_cast<float>(i), 0, 0}));
        part(g, xf, key("conveyor-frame"), pal_.conveyor, [&](MeshBuilder& b) {
            for (float z : {-0.55f, 0.55f}) {
                b.box(translation({kSegment / 2, 0.78f, z}), {kSegment, 0.15f, 0.06f});
                for (float x : {0.3f, kSegment - 0.3f}) b.box(translation({x, 0.35f, z}), {0.06f, 0.7f, 0.06f});
            }
            for (int r = 0; r < rollers; ++r) {
                const float x = kSegment * (static_cast<float>(r) + 0.5f) / static_cast<float>(rollers);
                b.cylinder(translation({x, 0.68f, -0.5f}) * rotationX(kHalfPi), 0.05f, 0.05f, 1.0f, seg);
            }
        });
    }
    const float length = kSegment * static_cast<float>(segments);
    const uint32_t xf = a_.transform(place);
    part(g, xf, key("conveyor-belt", length), pal_.belt,
         [&](MeshBuilder& b) { b.box(translation({length / 2, 0.75f, 0}), {length, 0.04f, 1.0f}); });
    return g;
}

int32_t FactoryKit::car(int32_t parent, const glm::mat4& place, uint32_t paint, bool wheels, const Joint* motion) {
    const int32_t g = a_.group(parent);
    const float length = 4.4f;
    const uint32_t xf = a_.transform(place);
    if (motion) {
        Joint j = *motion;
        j.transform = static_cast<int32_t>(xf);
        a_.joint(j);
    }
    part(g, xf, key("car-body"), paint, [&](MeshBuilder& b) {
        b.loft(
            glm::mat4(1.0f), length,
            [](float t) {
                const float top = roofLine(t), bottom = 0.3f;
                return LoftSection{(top + bottom) * 0.5f, (top - bottom) * 0.5f, bodyHalfWidth(t)};
            },
            detail_.carStations, detail_.carRing, 4.0f);
    });
    // The glazing band: a slightly wider, lower loft over the cabin, so the roof stays painted.
    part(g, xf, key("car-glass"), pal_.glass, [&](MeshBuilder& b) {
        const float t0 = 0.27f, t1 = 0.74f;
        b.loft(
            translation({(t0 + t1 - 1.0f) * 0.5f * length, 0, 0}), (t1 - t0) * length,
            [=](float u) {
                const float t = t0 + (t1 - t0) * u;
                const float top = roofLine(t) - 0.06f, bottom = 1.0f;
                return LoftSection{(top + bottom) * 0.5f, std::max(0.02f, (top - bottom) * 0.5f),
                                   bodyHalfWidth(t) * 0.97f + 0.02f};
            },
            std::max(4, detail_.carStations / 2), detail_.carRing, 4.0f);
    });
    if (!wheels) return g;
    for (float x : {-1.35f, 1.35f})
        for (float z : {-0.78f, 0.78f}) {
            const uint32_t wx = a_.transform(place * translation({x, 0.33f, z}));
            part(g, wx, key("car-wheel"), pal_.tyre, [&](MeshBuilder& b) {
                b.cylinder(rotationX(kHalfPi) * translation({0, -0.11f, 0}), 0.33f, 0.33f, 0.22f, detail_.round);
            });
        }
    return g;
}

}  // namespace vfc
