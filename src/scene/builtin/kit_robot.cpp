#include "scene/builtin/factory_kit.h"

#include <numbers>

namespace vfc {
namespace {

constexpr float kHalfPi = std::numbers::pi_v<float> * 0.5f;

// A cylinder lying along Z, centred on `at`.
void axleZ(MeshBuilder& b, const glm::vec3& at, float radius, float length, int segments) {
    b.cylinder(translation(at) * rotationX(kHalfPi) * translation({0, -length / 2, 0}), radius, radius, length, segments);
}

}  // namespace

int32_t FactoryKit::robot(int32_t parent, const glm::mat4& place, float s, Rng& rng) {
    const int32_t g = a_.group(parent);
    const int seg = detail_.round;
    const float l1 = 1.1f * s, l2 = 1.2f * s;
    // Joint angles: base swivel, shoulder, elbow, wrist roll, wrist bend.
    const float a1 = rng.uniform(-0.7f, 0.7f), a2 = rng.uniform(-0.5f, 0.25f), a3 = rng.uniform(-0.6f, 0.3f);
    const float a4 = rng.uniform(-1.5f, 1.5f), a5 = rng.uniform(-0.9f, 0.2f);
    const glm::mat4 turret = place * rotationY(a1);
    const glm::mat4 lower = turret * translation({0.15f * s, 0.9f * s, 0}) * rotationZ(a2);
    const glm::mat4 upper = lower * translation({0, l1, 0}) * rotationZ(a3);
    const glm::mat4 wrist = upper * translation({l2 + 0.2f * s, 0, 0}) * rotationX(a4);
    const glm::mat4 tool = wrist * rotationZ(a5);
    const uint32_t xBase = a_.transform(place), xTurret = a_.transform(turret), xLower = a_.transform(lower),
                   xUpper = a_.transform(upper), xWrist = a_.transform(wrist), xTool = a_.transform(tool);
    // The same chain as joints, each axis swinging about the pose drawn above: turret about Y,
    // shoulder and elbow about Z, wrist roll about X, wrist bend about Z.
    {
        auto axis = [&](int32_t parentJoint, const glm::mat4& at, const glm::vec3& about, float rest, float amplitude,
                        uint32_t xf) {
            Joint j;
            j.parent = parentJoint;
            j.place = at;
            j.turnAxis = about;
            j.turn = swing(rest, amplitude, xf);
            j.transform = static_cast<int32_t>(xf);
            return a_.joint(j);
        };
        const int32_t jTurret = axis(-1, place, {0, 1, 0}, a1, 0.6f, xTurret);
        const int32_t jLower = axis(jTurret, translation({0.15f * s, 0.9f * s, 0}), {0, 0, 1}, a2, 0.3f, xLower);
        const int32_t jUpper = axis(jLower, translation({0, l1, 0}), {0, 0, 1}, a3, 0.35f, xUpper);
        const int32_t jWrist = axis(jUpper, translation({l2 + 0.2f * s, 0, 0}), {1, 0, 0}, a4, 1.2f, xWrist);
        axis(jWrist, glm::mat4(1.0f), {0, 0, 1}, a5, 0.5f, xTool);
    }

    part(g, xBase, key("robot-plate", s), pal_.robotDark,
         [&](MeshBuilder& b) { b.box(translation({0, 0.04f * s, 0}), glm::vec3(1.0f, 0.08f, 1.0f) * s); });
    part(g, xBase, key("robot-column", s), pal_.robotDark,
         [&](MeshBuilder& b) { b.cylinder(translation({0, 0.08f * s, 0}), 0.34f * s, 0.30f * s, 0.45f * s, seg); });
    part(g, xTurret, key("robot-turret", s), pal_.robot, [&](MeshBuilder& b) {
        b.cylinder(translation({0, 0.53f * s, 0}), 0.30f * s, 0.28f * s, 0.25f * s, seg);
        b.box(translation({0.12f * s, 0.85f * s, 0}), glm::vec3(0.45f, 0.4f, 0.5f) * s);
    });
    part(g, xTurret, key("robot-motor1", s), pal_.robotDark, [&](MeshBuilder& b) {
        b.cylinder(translation({-0.25f * s, 0.6f * s, 0}), 0.1f * s, 0.1f * s, 0.35f * s, seg);
    });
    part(g, xLower, key("robot-lower-arm", s), pal_.robot, [&](MeshBuilder& b) {
        b.box(translation({0, l1 / 2, 0}), glm::vec3(0.22f * s, l1, 0.28f * s));
        axleZ(b, {0, 0, 0}, 0.17f * s, 0.36f * s, seg);
        axleZ(b, {0, l1, 0}, 0.15f * s, 0.34f * s, seg);
    });
    part(g, xUpper, key("robot-elbow", s), pal_.robot, [&](MeshBuilder& b) {
        b.box(translation({0.05f * s, 0, 0}), glm::vec3(0.5f, 0.3f, 0.3f) * s);
        axleZ(b, {-0.3f * s, 0, 0}, 0.14f * s, 0.3f * s, seg);  // counterweight
    });
    part(g, xUpper, key("robot-upper-arm", s), pal_.robot, [&](MeshBuilder& b) {
        b.cylinder(translation({0.2f * s, 0, 0}) * rotationZ(-kHalfPi), 0.13f * s, 0.09f * s, l2, seg);
    });
    part(g, xWrist, key("robot-wrist", s), pal_.robot,
         [&](MeshBuilder& b) { b.sphere(glm::mat4(1.0f), 0.13f * s, seg, detail_.sphereRings); });
    part(g, xTool, key("robot-weld-gun", s), pal_.tool, [&](MeshBuilder& b) {
        b.box(translation({0.12f * s, -0.1f * s, 0}), glm::vec3(0.14f, 0.3f, 0.12f) * s);
        b.cylinder(translation({0.2f * s, -0.25f * s, 0}) * rotationZ(-kHalfPi), 0.03f * s, 0.02f * s, 0.35f * s, seg);
        b.cylinder(translation({0.08f * s, -0.25f * s, 0}), 0.03f * s, 0.015f * s, 0.3f * s, seg);
    });
    if (!detail_.extraParts) return g;
    // The finer cell model: cable packs, the axis 2/3 motors and the tool changer.
    part(g, xLower, key("robot-cables-lower", s), pal_.belt, [&](MeshBuilder& b) {
        b.cylinder(translation({-0.16f * s, 0.1f * s, 0.1f * s}), 0.045f * s, 0.045f * s, l1 * 0.8f, seg);
    });
    part(g, xUpper, key("robot-cables-upper", s), pal_.belt, [&](MeshBuilder& b) {
        b.cylinder(translation({0.3f * s, 0.16f * s, 0}) * rotationZ(-kHalfPi), 0.04f * s, 0.04f * s, l2 * 0.8f, seg);
    });
    part(g, xLower, key("robot-motor2", s), pal_.robotDark,
         [&](MeshBuilder& b) { axleZ(b, {0, 0, 0.3f * s}, 0.11f * s, 0.3f * s, seg); });
    part(g, xUpper, key("robot-motor3", s), pal_.robotDark,
         [&](MeshBuilder& b) { axleZ(b, {-0.05f * s, 0, 0.25f * s}, 0.09f * s, 0.25f * s, seg); });
    part(g, xTool, key("robot-tool-changer", s), pal_.tool, [&](MeshBuilder& b) {
        b.cylinder(translation({0.02f * s, 0, 0}) * rotationZ(-kHalfPi), 0.1f * s, 0.1f * s, 0.06f * s, seg);
    });
    return g;
}

}  // namespace vfc
