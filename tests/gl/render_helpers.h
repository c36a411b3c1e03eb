#pragma once
// Rendering one frame of a scene off-screen, and a fixture with a context of its own, for the GL
// tests.

#include "draw/submit_mode.h"
#include "gl/gl_context.h"
#include "vfc/cull/culler.h"
#include "gl/readback.h"
#include "vfc/math/camera_pose.h"
#include "vfc/scene/scene.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace vfc::test {

// A fixture whose tests run in a fresh OSMesa context of their own.
class OsMesaTest : public ::testing::Test {
protected:
    void SetUp() override {
        std::string error;
        context_ = createHeadlessContext(HeadlessBackend::OsMesa, error);
        ASSERT_TRUE(context_) << error;
    }
    std::unique_ptr<GlContext> context_;
};

struct RenderedFrame {
    Image image;
    uint64_t drawCalls = 0, commands = 0, triangles = 0;
};

// Renders `scene` (authored hierarchy) from `pose` at width x height in the current context,
// culled with `cullerSpec`, submitted as `submit` says. Fails the test on any GL or culler error.
[[nodiscard]] RenderedFrame renderFrame(const Scene& scene, const CameraPose& pose, double fovY, int width, int height,
                                        const std::string& cullerSpec, SubmitMode submit = SubmitMode::Auto);

// The cube grid with two textured materials and an untextured one in runs along the leaf order
// (3 striped, 2 untextured, 3 checkered, ...), so batches split at texture changes.
[[nodiscard]] Scene texturedCubeGrid();
// Leaves that each draw two neighbouring leaves' items of `a` (the last one alone when the count
// is odd), under one root: in texturedCubeGrid(), leaves whose items change texture inside them.
[[nodiscard]] SceneHierarchy pairedLeaves(const SceneHierarchy& a);

}  // namespace vfc::test
