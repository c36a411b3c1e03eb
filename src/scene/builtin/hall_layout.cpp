#include "scene/builtin/hall_layout.h"

namespace vfc {

void buildHall(std::string_view name, const HallPlan& plan, uint64_t seed, Scene& out) {
    SceneAssembler a;
    FactoryKit kit(a, plan.detail);
    Rng rng(seed);
    const float length = plan.zoneLength * static_cast<float>(plan.zones.size());
    for (size_t zi = 0; zi < plan.zones.size(); ++zi) {
        const ZonePlan& zone = plan.zones[zi];
        const float x0 = plan.zoneLength * static_cast<float>(zi);
        const int32_t zg = a.group(SceneAssembler::kRoot);
        kit.hallSection(zg, x0, x0 + plan.zoneLength, plan.width, plan.height, plan.bay, zi == 0,
                        zi + 1 == plan.zones.size());
        for (int li = 0; li < zone.lines; ++li) {
            // Lines alternate sides of the 8 m walkway, moving outwards.
            const float side = (li % 2 == 0) ? -1.0f : 1.0f;
            const float z = side * (9.0f + plan.lineSpacing * static_cast<float>(li / 2));
            const glm::mat4 place = translation({x0 + 2.0f, 0, z});
            Rng lineRng = rng.fork();  // each line's layout independent of the others' draws
            switch (zone.kind) {
                case LineKind::Welding: addWeldingLine(kit, zg, place, zone.size, lineRng); break;
                case LineKind::Assembly: addAssemblyLine(kit, zg, place, zone.size, lineRng); break;
                case LineKind::Storage: addStorageLine(kit, zg, place, zone.size, lineRng); break;
                case LineKind::Machining: addMachiningLine(kit, zg, place, zone.size, lineRng); break;
            }
        }
    }
    const float eye = 1.7f;
    a.viewpoint("hall entrance", {1.5f, eye, 0}, {length, eye, 0}, 2.0 * length);
    a.viewpoint("hall far end", {length - 1.5f, eye, 0}, {0, eye, 0}, 2.0 * length);
    a.viewpoint("overview", {-10.0f, plan.height * 2.0f, -plan.width * 0.4f}, {length * 0.5f, 0, 0}, 3.0 * length);
    a.finish(name, out);
}

}  // namespace vfc
