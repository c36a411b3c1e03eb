// Case 1 of the paper: a car-factory shop floor (~184,000 polygons in ~3,800 graph nodes).
// Goods-in storage, press and machining shops, two body-shop zones of robot welding lines, two
// assembly zones and shipping storage, in a 240 m hall.
#include "scene/builtin/builtin_generators.h"
#include "scene/builtin/hall_layout.h"

namespace vfc {

void makeFactoryScene(uint64_t seed, Scene& out) {
    HallPlan plan;
    plan.zoneLength = 30.0f;
    plan.width = 80.0f;
    plan.height = 12.0f;
    plan.bay = 7.5f;
    plan.lineSpacing = 10.0f;
    plan.detail = KitDetail{8, 5, 14, 10, false};
    plan.zones = {
        {LineKind::Storage, 6, 4},  {LineKind::Machining, 6, 5}, {LineKind::Welding, 4, 4},  {LineKind::Welding, 4, 4},
        {LineKind::Assembly, 4, 4}, {LineKind::Assembly, 4, 4},  {LineKind::Machining, 6, 5}, {LineKind::Storage, 6, 4},
    };
    buildHall("factory", plan, seed, out);
}

}  // namespace vfc
