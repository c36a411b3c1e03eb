// Case 2 of the paper: a factory cell (~167,000 polygons in ~188 graph nodes). Few nodes with
// many polygons each: finely tessellated robots spot-welding a car body held in a fixture, an
// infeed with a handling robot, controllers and the safety fence around the cell.
#include "scene/builtin/builtin_generators.h"
#include "scene/builtin/factory_kit.h"

#include <numbers>

namespace vfc {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr float kLength = 16.0f, kWidth = 12.0f;

// The framing fixture: a base frame with clamp towers along both sides of the car.
void addFixture(FactoryKit& kit, int32_t parent, const glm::mat4& place, int clamps) {
    SceneAssembler& a = kit.assembler();
    const int32_t g = a.group(parent);
    const int seg = kit.detail().round;
    const uint32_t xf = a.transform(place);
    kit.part(g, xf, kit.key("fixture-base"), kit.palette().steel, [&](MeshBuilder& b) {
        b.box(translation({0, 0.25f, 0}), {5.0f, 0.5f, 2.2f});
        for (float x : {-2.0f, 0.0f, 2.0f}) b.cylinder(translation({x, 0.5f, 0}), 0.12f, 0.1f, 0.15f, seg);
    });
    for (int i = 0; i < clamps; ++i) {
        const float side = (i % 2 == 0) ? -1.0f : 1.0f;
        const float x = -2.0f + 4.0f * static_cast<float>(i / 2) / static_cast<float>(std::max(1, clamps / 2 - 1));
        const uint32_t cx = a.transform(place * translation({x, 0.5f, side * 1.0f}) * rotationY(side > 0 ? kPi : 0.0f));
        kit.part(g, cx, kit.key("fixture-clamp"), kit.palette().tool, [&](MeshBuilder& b) {
            b.cylinder(glm::mat4(1.0f), 0.08f, 0.08f, 0.6f, seg);
            b.box(translation({0, 0.65f, 0.15f}), {0.12f, 0.1f, 0.4f});
            b.cylinder(translation({0, 0.45f, 0.32f}), 0.05f, 0.04f, 0.15f, seg);
            b.sphere(translation({0, 0.65f, 0}), 0.07f, seg, kit.detail().sphereRings / 2);
        });
    }
}

}  // namespace

void makeCellScene(uint64_t seed, Scene& out) {
    SceneAssembler a;
    FactoryKit kit(a, KitDetail{90, 30, 210, 96, true});
    Rng rng(seed);
    const int32_t root = SceneAssembler::kRoot;

    // Enclosure: floor, lamps and the fence on all four sides.
    const int32_t enclosure = a.group(root);
    {
        const uint32_t xf = a.transform(glm::mat4(1.0f));
        kit.part(enclosure, xf, kit.key("cell-floor"), kit.palette().concrete,
                 [&](MeshBuilder& b) { b.box(translation({kLength / 2, -0.1f, 0}), {kLength + 1, 0.2f, kWidth + 1}); });
        kit.part(enclosure, xf, kit.key("cell-markings"), kit.palette().marking, [&](MeshBuilder& b) {
            for (float z : {-kWidth / 2 + 0.5f, kWidth / 2 - 0.5f}) b.box(translation({kLength / 2, 0.005f, z}), {kLength - 1, 0.01f, 0.1f});
        });
        const int32_t lamps = a.group(enclosure);
        for (float x : {4.0f, 8.0f, 12.0f})
            for (float z : {-3.0f, 3.0f}) {
                const uint32_t lx = a.transform(translation({x, 4.5f, z}));
                kit.part(lamps, lx, kit.key("lamp"), kit.palette().lamp, [&](MeshBuilder& b) {
                    b.cylinder(translation({0, -1.3f, 0}), 0.45f, 0.12f, 0.3f, kit.detail().round);
                    b.cylinder(translation({0, -1.0f, 0}), 0.02f, 0.02f, 1.0f, 8, false);
                });
            }
        const int32_t perimeter = a.group(enclosure);
        const int along = static_cast<int>(kLength / 2), across = static_cast<int>(kWidth / 2);
        kit.fence(perimeter, translation({0, 0, -kWidth / 2}), along);
        kit.fence(perimeter, translation({kLength, 0, kWidth / 2}) * rotationY(kPi), along);
        kit.fence(perimeter, translation({0, 0, kWidth / 2}) * rotationY(kPi / 2), across);
        kit.fence(perimeter, translation({kLength, 0, -kWidth / 2}) * rotationY(-kPi / 2), across);
    }

    // Framing station: the car body in its fixture and four welding robots around it.
    const int32_t station = a.group(root);
    {
        const int32_t line = a.group(station);
        const glm::mat4 centre = translation({kLength / 2, 0, 0});
        addFixture(kit, line, centre, 8);
        kit.car(line, centre * translation({0, 0.25f, 0}), kit.palette().wall, false);
        for (float x : {-1.6f, 1.6f})
            for (float side : {-1.0f, 1.0f})
                kit.robot(line, centre * translation({x + rng.uniform(-0.3f, 0.3f), 0, side * 2.6f}) * rotationY(side * kPi / 2),
                          1.0f, rng);
    }

    // Infeed and outfeed: conveyors along the north fence with a handling robot at each.
    const int32_t feed = a.group(root);
    {
        const int32_t line = a.group(feed);
        for (int k = 0; k < 2; ++k) {
            const float x0 = k == 0 ? 0.8f : kLength - 0.8f - 6.0f;
            kit.conveyor(line, translation({x0, 0, -kWidth / 2 + 1.4f}), 2);
            kit.robot(line, translation({k == 0 ? 7.4f : kLength - 7.4f, 0, -kWidth / 2 + 3.0f}) * rotationY(kPi / 2), 1.25f,
                      rng);
        }
    }

    // Periphery: robot controllers and the operator's bench along the south fence.
    const int32_t periphery = a.group(root);
    {
        const int32_t line = a.group(periphery);
        for (int i = 0; i < 6; ++i)
            kit.cabinet(line, translation({1.5f + 1.4f * static_cast<float>(i), 0, kWidth / 2 - 0.6f}) * rotationY(kPi));
        kit.workbench(line, translation({kLength - 3.0f, 0, kWidth / 2 - 0.9f}) * rotationY(kPi));
    }

    a.viewpoint("cell entrance", {0.8f, 1.7f, 0.6f}, {kLength, 1.2f, 0}, 100.0);
    a.viewpoint("cell far end", {kLength - 0.8f, 1.7f, -0.6f}, {0, 1.2f, 0}, 100.0);
    a.viewpoint("overview", {-4.0f, 7.0f, -9.0f}, {kLength / 2, 0, 0}, 200.0);
    a.finish("cell", out);
}

}  // namespace vfc
