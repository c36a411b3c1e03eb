#include "scene/builtin/factory_kit.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vfc {
namespace {

constexpr float kHalfPi = std::numbers::pi_v<float> * 0.5f;
constexpr float kStation = 6.0f;  // station pitch along a line (m)

float along(int i, float pitch) { return pitch * (static_cast<float>(i) + 0.5f); }

// A car body riding a line's conveyor at 0.5 m/s from `x`, back to the start at the line's end:
// placed at `place` * (slide along +X) * `after`.
Joint conveyorRide(const glm::mat4& place, float x, float length, const glm::mat4& after) {
    constexpr float kSpeed = 0.5f, kTwoPi = 2.0f * std::numbers::pi_v<float>;
    Joint j;
    j.place = place;
    j.slide.wave = JointMotion::Wave::Sawtooth;
    j.slide.amplitude = length;
    j.slide.omega = kTwoPi * kSpeed / length;
    j.slide.phase = kTwoPi * x / length;
    j.after = after;
    return j;
}

}  // namespace

int32_t addWeldingLine(FactoryKit& kit, int32_t parent, const glm::mat4& place, int stations, Rng& rng) {
    SceneAssembler& a = kit.assembler();
    const int32_t line = a.group(parent);
    kit.conveyor(line, place, 2 * stations);
    for (int i = 0; i < stations; ++i) {
        const float x = along(i, kStation);
        const float yaw = rng.uniform(-0.01f, 0.01f);
        const Joint ride = conveyorRide(place * translation({0, 0.77f, 0}), x, kStation * static_cast<float>(stations),
                                        rotationY(yaw));
        kit.car(line, place * translation({x, 0.77f, 0}) * rotationY(yaw), kit.palette().wall, false, &ride);
        // A robot on each side, turned towards the car on the conveyor.
        for (float side : {-1.0f, 1.0f}) {
            const float scale = rng.chance(0.5f) ? 1.0f : 1.25f;
            kit.robot(line, place * translation({x + rng.uniform(-0.8f, 0.8f), 0, side * 2.2f}) * rotationY(side * kHalfPi),
                      scale, rng);
        }
    }
    // Safety fences behind the robots, a controller cabinet at the line's end.
    for (float side : {-1.0f, 1.0f})
        kit.fence(line, place * translation({0, 0, side * 3.6f}), 3 * stations);
    kit.cabinet(line, place * translation({kStation * static_cast<float>(stations) + 1.0f, 0, 2.5f}));
    return line;
}

int32_t addAssemblyLine(FactoryKit& kit, int32_t parent, const glm::mat4& place, int stations, Rng& rng) {
    SceneAssembler& a = kit.assembler();
    const int32_t line = a.group(parent);
    kit.conveyor(line, place, 2 * stations);
    for (int i = 0; i < stations; ++i) {
        const float x = along(i, kStation);
        const Joint ride = conveyorRide(place * translation({0, 0.77f, 0}), x, kStation * static_cast<float>(stations),
                                        glm::mat4(1.0f));
        kit.car(line, place * translation({x, 0.77f, 0}), kit.randomPaint(rng), true, &ride);
        for (float side : {-1.0f, 1.0f})
            kit.workbench(line, place * translation({x + rng.uniform(-1.0f, 1.0f), 0, side * 2.4f}) *
                                    rotationY(side > 0 ? 0.0f : std::numbers::pi_v<float>));
    }
    kit.cabinet(line, place * translation({kStation * static_cast<float>(stations) + 1.0f, 0, -2.0f}));
    return line;
}

int32_t addStorageLine(FactoryKit& kit, int32_t parent, const glm::mat4& place, int racks, Rng& rng) {
    SceneAssembler& a = kit.assembler();
    const int32_t line = a.group(parent);
    // Racks back to back in two rows, a forklift parked in the aisle beside them.
    const int perRow = (racks + 1) / 2;
    for (int i = 0; i < racks; ++i) {
        const float z = (i < perRow) ? -0.6f : 0.6f;
        const int slot = i < perRow ? i : i - perRow;
        kit.rack(line, place * translation({9.0f * static_cast<float>(slot), 0, z}), 3, 4, rng);
    }
    // (One expression, as it always was: splitting it could reorder its two draws.)
    const glm::mat4 parked = place * translation({rng.uniform(2.0f, 9.0f * static_cast<float>(perRow) - 4.0f), 0, 2.6f}) *
                             rotationY(rng.chance(0.5f) ? 0.0f : std::numbers::pi_v<float>);
    // Under --animate it drives up and down the aisle, through where it was parked.
    const glm::mat4 inLine = glm::inverse(place) * parked;
    const float lo = 2.0f, hi = 9.0f * static_cast<float>(perRow) - 4.0f;
    Joint drive;
    drive.place = place * translation({0, 0, 2.6f});
    drive.slide.offset = 0.5f * (lo + hi);
    drive.slide.amplitude = 0.5f * (hi - lo);
    drive.slide.omega = 0.25f;
    drive.slide.phase = std::asin(std::clamp((inLine[3].x - drive.slide.offset) / drive.slide.amplitude, -1.0f, 1.0f));
    drive.after = rotationY(inLine[0][0] < 0.0f ? std::numbers::pi_v<float> : 0.0f);
    kit.forklift(line, parked, &drive);
    return line;
}

int32_t addMachiningLine(FactoryKit& kit, int32_t parent, const glm::mat4& place, int machines, Rng& rng) {
    SceneAssembler& a = kit.assembler();
    const int32_t line = a.group(parent);
    for (int i = 0; i < machines; ++i) {
        const glm::mat4 at = place * translation({along(i, 5.0f), 0, 0});
        // Machine kinds rotate along the line; every kind has the same part count.
        switch ((i + static_cast<int>(rng.below(3))) % 3) {
            case 0: kit.cncMachine(line, at); break;
            case 1: kit.lathe(line, at); break;
            default: kit.press(line, at); break;
        }
        kit.workbench(line, place * translation({along(i, 5.0f), 0, 2.6f}));
    }
    return line;
}

}  // namespace vfc
