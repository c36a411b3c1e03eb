#pragma once
// The one loop from leaves to draw calls, shared by the renderer and the item-id oracle: both must
// issue the same draw items in the same order (ascending leaf, then the leaf's own item order), or
// the oracle's depth test would resolve ties differently from the frame it stands for.

#include <cstdint>

#include "vfc/scene/scene.h"

namespace vfc {

// Calls fn(leaf, drawItem) for every draw item with indices of the leaves [begin, end) of `h`.
template <class Fn>
void forEachLeafDrawItem(const Scene& scene, const SceneHierarchy& h, uint32_t begin, uint32_t end, Fn&& fn) {
    for (uint32_t leaf = begin; leaf < end; ++leaf) {
        for (uint32_t k = h.leafDrawBegin[leaf]; k < h.leafDrawBegin[leaf + 1]; ++k) {
            const DrawItem& d = scene.drawItems[h.leafDrawItems[k]];
            if (d.indexCount != 0) fn(leaf, d);
        }
    }
}

}  // namespace vfc
