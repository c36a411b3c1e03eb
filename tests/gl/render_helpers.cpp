#include "render_helpers.h"

#include "test_scene.h"

#include "vfc/cull/registry.h"
#include "gl/gl_loader.h"
#include "gl/render_target.h"
#include "gl/renderer.h"
#include "vfc/math/frustum.h"
#include "vfc/scene/hierarchy_builder.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace vfc::test {

RenderedFrame renderFrame(const Scene& scene, const CameraPose& pose, double fovY, int width, int height,
                          const std::string& cullerSpec, SubmitMode submit) {
    RenderedFrame out;
    std::string error;
    RenderTarget target;
    EXPECT_TRUE(target.create(width, height, error)) << error;
    Renderer renderer;
    EXPECT_TRUE(renderer.init(scene, submit, error)) << error;
    auto culler = createCuller(cullerSpec, error);
    EXPECT_TRUE(culler) << error;
    if (!culler) return out;
    const SceneHierarchy& h = scene.authored;
    culler->bind(h.bvh);
    const Projection projection = Projection::perspective(fovY, double(width) / height, 0.1, 100.0);
    Frustum frustum;
    const auto frustumError = makeFrustum(pose, projection, h.bvh.coordinateBound, frustum);
    EXPECT_FALSE(frustumError) << *frustumError;
    VisibleSet visible;
    culler->cull(frustum, visible, nullptr);
    target.bind();
    DrawCounters counters;
    renderer.draw(h, visible, pose, projection, counters);
    out.image = readPixels(width, height);
    out.drawCalls = counters.drawCalls;
    out.commands = counters.commands;
    out.triangles = counters.triangles;
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    return out;
}

Scene texturedCubeGrid() {
    Scene s = makeCubeGridScene(8, 5);
    s.textures.push_back({"stripes", 4, 1, {250, 40, 40, 255, 40, 250, 40, 255, 40, 40, 250, 255, 250, 250, 40, 255}});
    const auto red = static_cast<int32_t>(s.textures.size() - 1), checker = 0;
    s.materials.push_back({"striped", glm::vec4(1.0f), red});
    s.materials.push_back({"checkered", glm::vec4(0.8f), checker});
    const auto striped = static_cast<uint32_t>(s.materials.size() - 2);
    // Leaf order runs: 3 striped, 2 untextured, 3 checkered, ... so batches split at texture changes.
    for (size_t i = 1; i < s.drawItems.size(); ++i) {
        const size_t phase = i % 8;
        if (phase < 3) s.drawItems[i].material = striped;
        else if (phase >= 5) s.drawItems[i].material = striped + 1;
    }
    return s;
}

SceneHierarchy pairedLeaves(const SceneHierarchy& a) {
    const CullHierarchy& h = a.bvh;
    HierarchyBuilder b;
    const int32_t root = b.addGroup(HierarchyBuilder::kNoParent);
    SceneHierarchy r;
    for (uint32_t j = 0; j < h.leafCount(); j += 2) {
        const uint32_t last = std::min(j + 2, h.leafCount());
        Aabb box;
        uint32_t triangles = 0;
        r.leafDrawBegin.push_back(static_cast<uint32_t>(r.leafDrawItems.size()));
        for (uint32_t l = j; l < last; ++l) {
            box.expand(h.aabb[h.leafNode[l]]);
            triangles += h.leafTriangles[l];
            for (uint32_t k = a.leafDrawBegin[l]; k < a.leafDrawBegin[l + 1]; ++k) r.leafDrawItems.push_back(a.leafDrawItems[k]);
        }
        b.addLeafBox(root, box, triangles);
    }
    r.leafDrawBegin.push_back(static_cast<uint32_t>(r.leafDrawItems.size()));
    r.bvh = b.build();
    return r;
}

}  // namespace vfc::test
