#include "render_helpers.h"

#include "vfc/cull/registry.h"
#include "gl/gl_loader.h"
#include "gl/render_target.h"
#include "gl/renderer.h"
#include "vfc/math/frustum.h"

#include <gtest/gtest.h>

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

}  // namespace vfc::test
