// Case 3 of the paper: a factory shop floor (~52,000 polygons in ~1,274 graph nodes): a smaller
// hall with storage, machining, a welding cell line and assembly benches.
#include "scene/builtin/builtin_generators.h"
#include "scene/builtin/hall_layout.h"

namespace vfc {

void makeShopfloorScene(uint64_t seed, Scene& out) {
    HallPlan plan;
    plan.zoneLength = 32.0f;
    plan.width = 64.0f;
    plan.height = 9.0f;
    plan.bay = 8.0f;
    plan.lineSpacing = 9.0f;
    plan.detail = KitDetail{8, 4, 12, 8, false};
    plan.zones = {
        {LineKind::Storage, 4, 5},
        {LineKind::Machining, 6, 6},
        {LineKind::Welding, 2, 2},
        {LineKind::Assembly, 2, 3},
    };
    buildHall("shopfloor", plan, seed, out);
}

}  // namespace vfc
