#include "scene/builtin/factory_kit.h"

#include <numbers>

namespace vfc {
namespace {

constexpr float kHalfPi = std::numbers::pi_v<float> * 0.5f;

// Cylinder lying along X starting at `at`.
void axleX(MeshBuilder& b, const glm::vec3& at, float r0, float r1, float length, int segments) {
    b.cylinder(translation(at) * rotationZ(-kHalfPi), r0, r1, length, segments);
}

}  // namespace

int32_t FactoryKit::cncMachine(int32_t parent, const glm::mat4& place) {
    const int32_t g = a_.group(parent);
    const uint32_t xf = a_.transform(place);
    const int seg = detail_.round;
    part(g, xf, key("cnc-body"), pal_.machine, [&](MeshBuilder& b) {
        b.box(translation({0, 1.1f, 0}), {3.0f, 2.2f, 2.0f});
        b.box(translation({0, 0.1f, 0}), {3.2f, 0.2f, 2.2f});  // plinth
    });
    part(g, xf, key("cnc-door"), pal_.glass, [&](MeshBuilder& b) { b.box(translation({0.2f, 1.2f, 1.02f}), {1.6f, 1.2f, 0.04f}); });
    part(g, xf, key("cnc-panel"), pal_.screen, [&](MeshBuilder& b) {
        b.box(translation({1.35f, 1.5f, 1.2f}), {0.5f, 0.7f, 0.12f});
        b.box(translation({1.35f, 1.0f, 1.1f}), {0.06f, 0.4f, 0.06f});
    });
    part(g, xf, key("cnc-spindle"), pal_.tool, [&](MeshBuilder& b) {
        b.cylinder(translation({0.2f, 1.1f, 0.3f}), 0.18f, 0.12f, 0.9f, seg);
        b.cylinder(translation({0.2f, 0.8f, 0.3f}), 0.04f, 0.02f, 0.3f, seg);
    });
    part(g, xf, key("cnc-chip-conveyor"), pal_.machineAccent,
         [&](MeshBuilder& b) { b.box(translation({-1.9f, 0.6f, 0.3f}), {0.8f, 1.2f, 0.6f}); });
    part(g, xf, key("cnc-signal-lamp"), pal_.lamp, [&](MeshBuilder& b) {
        b.cylinder(translation({-1.3f, 2.2f, -0.8f}), 0.04f, 0.04f, 0.6f, seg);
        b.cylinder(translation({-1.3f, 2.5f, -0.8f}), 0.07f, 0.07f, 0.3f, seg);
    });
    return g;
}

int32_t FactoryKit::lathe(int32_t parent, const glm::mat4& place) {
    const int32_t g = a_.group(parent);
    const uint32_t xf = a_.transform(place);
    const int seg = detail_.round;
    part(g, xf, key("lathe-bed"), pal_.machineAccent, [&](MeshBuilder& b) {
        b.box(translation({0, 0.45f, 0}), {3.4f, 0.9f, 0.9f});
        b.box(translation({0, 0.95f, 0}), {3.2f, 0.1f, 0.5f});
    });
    part(g, xf, key("lathe-headstock"), pal_.machine,
         [&](MeshBuilder& b) { b.box(translation({-1.3f, 1.3f, 0}), {0.8f, 0.7f, 0.8f}); });
    part(g, xf, key("lathe-chuck"), pal_.tool, [&](MeshBuilder& b) {
        axleX(b, {-0.9f, 1.3f, 0}, 0.2f, 0.2f, 0.15f, seg);
        axleX(b, {-0.75f, 1.3f, 0}, 0.06f, 0.05f, 1.2f, seg);  // workpiece
    });
    part(g, xf, key("lathe-tailstock"), pal_.machine, [&](MeshBuilder& b) {
        b.box(translation({1.2f, 1.2f, 0}), {0.5f, 0.5f, 0.5f});
        axleX(b, {0.9f, 1.3f, 0}, 0.05f, 0.03f, 0.3f, seg);
    });
    part(g, xf, key("lathe-carriage"), pal_.machine, [&](MeshBuilder& b) {
        b.box(translation({0.1f, 1.1f, 0.1f}), {0.6f, 0.2f, 0.7f});
        b.box(translation({0.1f, 0.8f, 0.5f}), {0.5f, 0.4f, 0.1f});
    });
    part(g, xf, key("lathe-panel"), pal_.screen,
         [&](MeshBuilder& b) { b.box(translation({-1.3f, 1.9f, 0.3f}), {0.5f, 0.4f, 0.1f}); });
    return g;
}

int32_t FactoryKit::press(int32_t parent, const glm::mat4& place) {
    const int32_t g = a_.group(parent);
    const uint32_t xf = a_.transform(place);
    part(g, xf, key("press-frame"), pal_.machineAccent, [&](MeshBuilder& b) {
        for (float x : {-1.2f, 1.2f})
            for (float z : {-0.8f, 0.8f}) b.box(translation({x, 2.0f, z}), {0.4f, 4.0f, 0.4f});
    });
    part(g, xf, key("press-crown"), pal_.machineAccent,
         [&](MeshBuilder& b) { b.box(translation({0, 4.4f, 0}), {3.0f, 0.8f, 2.0f}); });
    part(g, xf, key("press-ram"), pal_.machine, [&](MeshBuilder& b) { b.box(translation({0, 2.8f, 0}), {2.0f, 0.6f, 1.4f}); });
    part(g, xf, key("press-bolster"), pal_.machine, [&](MeshBuilder& b) { b.box(translation({0, 0.6f, 0}), {2.6f, 1.2f, 1.8f}); });
    part(g, xf, key("press-flywheel"), pal_.robotDark, [&](MeshBuilder& b) {
        b.cylinder(translation({1.0f, 4.4f, 1.0f}) * rotationX(kHalfPi), 0.6f, 0.6f, 0.25f, detail_.round);
    });
    part(g, xf, key("press-panel"), pal_.screen, [&](MeshBuilder& b) { b.box(translation({1.8f, 1.4f, 1.0f}), {0.4f, 0.6f, 0.15f}); });
    return g;
}

int32_t FactoryKit::workbench(int32_t parent, const glm::mat4& place) {
    const int32_t g = a_.group(parent);
    const uint32_t xf = a_.transform(place);
    part(g, xf, key("bench-table"), pal_.wood, [&](MeshBuilder& b) {
        b.box(translation({0, 0.88f, 0}), {2.0f, 0.05f, 0.8f});
        for (float x : {-0.95f, 0.95f})
            for (float z : {-0.35f, 0.35f}) b.box(translation({x, 0.43f, z}), {0.05f, 0.86f, 0.05f});
    });
    part(g, xf, key("bench-drawers"), pal_.cabinet, [&](MeshBuilder& b) { b.box(translation({0.6f, 0.5f, 0}), {0.6f, 0.7f, 0.7f}); });
    part(g, xf, key("bench-tool-board"), pal_.rackFrame, [&](MeshBuilder& b) {
        b.box(translation({0, 1.5f, -0.38f}), {2.0f, 1.0f, 0.03f});
        for (int i = 0; i < 6; ++i) b.box(translation({-0.8f + 0.32f * static_cast<float>(i), 1.5f, -0.33f}), {0.04f, 0.3f, 0.06f});
    });
    part(g, xf, key("bench-vise"), pal_.tool, [&](MeshBuilder& b) {
        b.box(translation({-0.7f, 0.98f, 0.2f}), {0.25f, 0.14f, 0.2f});
        b.box(translation({-0.7f, 1.05f, 0.33f}), {0.25f, 0.14f, 0.04f});
    });
    part(g, xf, key("bench-monitor"), pal_.screen, [&](MeshBuilder& b) {
        b.box(translation({0.1f, 1.2f, -0.2f}), {0.55f, 0.35f, 0.04f});
        b.box(translation({0.1f, 0.97f, -0.2f}), {0.05f, 0.14f, 0.05f});
    });
    return g;
}

int32_t FactoryKit::cabinet(int32_t parent, const glm::mat4& place) {
    const int32_t g = a_.group(parent);
    const uint32_t xf = a_.transform(place);
    part(g, xf, key("cabinet-body"), pal_.cabinet, [&](MeshBuilder& b) {
        b.box(translation({0, 1.0f, 0}), {1.2f, 2.0f, 0.5f});
        b.box(translation({0, 0.05f, 0}), {1.24f, 0.1f, 0.54f});
    });
    part(g, xf, key("cabinet-front"), pal_.screen, [&](MeshBuilder& b) {
        b.box(translation({-0.3f, 1.4f, 0.26f}), {0.35f, 0.25f, 0.02f});
        b.box(translation({0.45f, 1.0f, 0.27f}), {0.04f, 0.3f, 0.04f});
    });
    return g;
}

int32_t FactoryKit::fence(int32_t parent, const glm::mat4& place, int panels) {
    const int32_t g = a_.group(parent);
    const int bars = detail_.extraParts ? 16 : 4;
    for (int i = 0; i < panels; ++i) {
        const uint32_t xf = a_.transform(place * translation({2.0f * static_cast<float>(i), 0, 0}));
        part(g, xf, key("fence-panel", static_cast<float>(bars)), pal_.fence, [&](MeshBuilder& b) {
            b.box(translation({0.03f, 1.1f, 0}), {0.06f, 2.2f, 0.06f});  // post
            b.box(translation({1.0f, 2.05f, 0}), {1.9f, 0.04f, 0.03f});
            b.box(translation({1.0f, 0.2f, 0}), {1.9f, 0.04f, 0.03f});
            for (int k = 0; k < bars; ++k)
                b.box(translation({0.1f + 1.8f * (static_cast<float>(k) + 0.5f) / static_cast<float>(bars), 1.12f, 0}),
                      {0.015f, 1.8f, 0.015f});
        });
    }
    return g;
}

}  // namespace vfc
