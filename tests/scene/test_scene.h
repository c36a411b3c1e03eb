#pragma once
// A small scene for tests that must not depend on a scene generator: a floor and a grid of coloured
// cubes (one draw item and one hierarchy leaf each), rows as inner nodes, one viewpoint.

#include "vfc/scene/scene.h"

namespace vfc::test {

[[nodiscard]] Scene makeCubeGridScene(int columns = 6, int rows = 4);

// An imported CAD part as exporters write them: no camera, modelled in millimetres far from the
// origin and placed by a node transform (translated, rotated Z-up to Y-up, scaled by `scale`):
// a long bar with a block at one end, about 40 x 6 x 4 units at scale 0.01, its centre near
// (7000, -2500, 4000) * scale / 0.01.
[[nodiscard]] Scene makeOffCentrePartScene(float scale = 0.01f);

// Three unit-material boxes seen from viewpoint 0 (at z = 5, looking down -z): a 2-unit box at the
// origin, a unit box straight behind it, centred at z = `hiddenCentreZ` (fully hidden, and drawn
// first, so only the depth test hides it; centred near 0.5 it lies inside the front box, its face
// just behind the front box's) and one far to the side (off-screen); OccludedBoxes names their
// draw items.
struct OccludedBoxes {
    static constexpr uint32_t hiddenDrawItem = 0, frontDrawItem = 1, offscreenDrawItem = 2;
};
[[nodiscard]] Scene makeOccludedBoxesScene(float hiddenCentreZ = -4.0f);

// The same front box (draw item 0) and viewpoint, and behind its face an inner node of `count`
// cubes of 0.2 units in a row along x (draw items 1 on), their faces towards the viewer at z =
// `faceZ` (below 1: inside the front box, hidden).
[[nodiscard]] Scene makeWallAndHiddenGroupScene(float faceZ, int count);

// A wall far from the origin: viewpoint 0 at (x0, 0, 0) looks along +x at a thin wall (draw item
// 0) kFarOutWallDistance away, and behind it kFarOutWallBoxes red boxes of 1 x 2.4 x 2.4 on a grid,
// the first 5 cm behind the wall, each next one a centimetre further, in inner nodes of
// `boxesPerGroup` (1: under the root). 6 km out, the GPU's window depth at the wall is coarser
// than those gaps: boxes show through the wall in some pixels of the frames of `none`.
inline constexpr float kFarOutWallDistance = 100.0f;
inline constexpr int kFarOutWallBoxes = 56;
[[nodiscard]] Scene makeFarOutWallScene(float x0, int boxesPerGroup);

}  // namespace vfc::test
