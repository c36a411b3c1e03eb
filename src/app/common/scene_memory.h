#pragma once
// What a loaded scene holds in CPU memory, by part, for the capture summary's memory figures
// (docs/drawing.md, "Memory"): the vectors' sizes, not the allocator's overhead.

#include <cstdint>

#include "vfc/scene/scene.h"

namespace vfc {

struct SceneMemory {
    uint64_t geometryBytes = 0;   // vertices, indices, draw items, transforms, materials, textures
    uint64_t hierarchyBytes = 0;  // both hierarchies: node arrays and leaf -> draw item tables
    [[nodiscard]] uint64_t total() const { return geometryBytes + hierarchyBytes; }
};

[[nodiscard]] SceneMemory sceneMemory(const Scene& scene);

}  // namespace vfc
