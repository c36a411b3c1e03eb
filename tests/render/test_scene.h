#pragma once
// A small scene for render tests that need no scene generator: a floor and a grid of coloured
// cubes (one draw item and one hierarchy leaf each), rows as inner nodes, one viewpoint.

#include "scene/scene.h"

namespace vfc::test {

[[nodiscard]] Scene makeCubeGridScene(int columns = 6, int rows = 4);

}  // namespace vfc::test
