#pragma once
// One generator per built-in scene (each in its own file); builtin_scenes.cpp dispatches by name.

#include "vfc/scene/scene.h"

#include <cstdint>

namespace vfc {

void makeFactoryScene(uint64_t seed, Scene& out);
void makeCellScene(uint64_t seed, Scene& out);
void makeShopfloorScene(uint64_t seed, Scene& out);
void makeCityScene(uint64_t seed, Scene& out);

// The scaling study's generators (scene/builtin_scenes.h's makeScalingScene).
inline constexpr int kCityBlocksPerSide = 128;  // the built-in city: 16 x 16 districts of 8 x 8 blocks
void makeCityOfBlocks(uint64_t seed, int blocksPerSide, Scene& out);
void makeRandomBoxesScene(uint64_t seed, uint32_t leaves, Scene& out);

}  // namespace vfc
