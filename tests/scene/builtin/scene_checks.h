#pragma once
// Checks the generated scenes' tests share: a valid hierarchy whose leaf volumes hold their
// geometry.
#include "vfc/scene/scene.h"

#include <gtest/gtest.h>

namespace vfc::test {

// Every `stride`-th leaf: each vertex it draws, moved by its transform, lies in the leaf's OBB and
// sphere (what a culler tests stands for what is drawn).
inline void expectLeavesEncloseTheirGeometry(const Scene& s, uint32_t stride) {
    const CullHierarchy& h = s.authored.bvh;
    const auto error = h.validate();
    ASSERT_FALSE(error.has_value()) << *error;
    ASSERT_EQ(s.authored.leafDrawBegin.size(), h.leafCount() + 1);
    EXPECT_EQ(h.leafTrianglePrefix.back(), s.triangleCount);
    for (uint32_t l = 0; l < h.leafCount(); l += stride) {
        const DrawItem& d = s.drawItems[s.authored.leafDrawItems[s.authored.leafDrawBegin[l]]];
        const glm::mat4& m = s.transforms[d.transform];
        for (uint32_t k = 0; k < d.indexCount; ++k) {
            const glm::vec3 p{m * glm::vec4(s.vertices[d.baseVertex + s.indices[d.firstIndex + k]].position, 1.0f)};
            ASSERT_TRUE(contains(h.obb[h.leafNode[l]], p, 1e-3f)) << "leaf " << l;
            ASSERT_TRUE(contains(h.sphere[h.leafNode[l]], p, 1e-3f)) << "leaf " << l;
            ASSERT_TRUE(contains(h.aabb[h.leafNode[l]], Aabb{p, p}, 1e-3f)) << "leaf " << l;
        }
    }
}

}  // namespace vfc::test
