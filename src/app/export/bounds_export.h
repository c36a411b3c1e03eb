#pragma once
// `vfcview export-bounds`: every node of a scene's culling hierarchy with its world-space AABB,
// sphere and OBB, as JSON (format in docs/formats.md, "Bounds").

#include "vfc/scene/scene.h"

#include <string>

namespace vfc {

[[nodiscard]] std::string boundsJson(const Scene& scene, HierarchyKind kind);

}  // namespace vfc
