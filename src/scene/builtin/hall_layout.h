#pragma once
// A factory hall laid out from a plan: zones one after another along +X, each with its slice of
// the hall structure and its lines on both sides of a central walkway (z = 0), so a walk along
// the X axis passes every zone. Used by the `factory` and `shopfloor` cases.

#include "scene/builtin/factory_kit.h"

#include <string_view>
#include <vector>

namespace vfc {

enum class LineKind : uint8_t { Welding, Assembly, Storage, Machining };

struct ZonePlan {
    LineKind kind;
    int lines;  // parallel lines in the zone, alternating sides of the walkway
    int size;   // stations (welding, assembly), racks (storage) or machines (machining) per line
};

struct HallPlan {
    float zoneLength = 30.0f;
    float width = 60.0f;
    float height = 10.0f;
    float bay = 7.5f;          // pillar spacing
    float lineSpacing = 10.0f;  // distance between parallel lines on one side
    KitDetail detail;
    std::vector<ZonePlan> zones;
};

void buildHall(std::string_view name, const HallPlan& plan, uint64_t seed, Scene& out);

}  // namespace vfc
