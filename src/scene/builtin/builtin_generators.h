#pragma once
// One generator per built-in scene (each in its own file); builtin_scenes.cpp dispatches by name.

#include "vfc/scene/scene.h"

#include <cstdint>

namespace vfc {

void makeFactoryScene(uint64_t seed, Scene& out);
void makeCellScene(uint64_t seed, Scene& out);
void makeShopfloorScene(uint64_t seed, Scene& out);
void makeCityScene(uint64_t seed, Scene& out);

}  // namespace vfc
