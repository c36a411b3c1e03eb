#pragma once
// What the occluders' GL tests share: one GL context with one scene on the GPU, a frame drawn as
// the capture and the viewer draw it (frustum culler, occlusion stage, renderer over the stage's
// depth seed), the occluder alone over a given set, and the item-id oracle. Failures to set up are
// reported as test failures (gtest), not thrown.

#include <memory>
#include <string>
#include <vector>

#include "gl/gl_context.h"
#include "gl/item_id_render.h"
#include "gl/readback.h"
#include "gl/render_target.h"
#include "gl/renderer.h"
#include "occlusion/occluder.h"
#include "vfc/cull/culler.h"
#include "vfc/scene/scene.h"

namespace vfc::test {

constexpr int kWidth = 320, kHeight = 180;

// One GL context, one scene on the GPU, and what a frame needs around it.
class Rig {
public:
    explicit Rig(Scene s);
    [[nodiscard]] std::unique_ptr<Occluder> occluder(const std::string& spec);
    // Viewpoint 0's projection for a width x height view.
    [[nodiscard]] Projection projection(int width, int height) const;
    // Culls with `culler`, occludes with `occluder`, draws what is left over the occluder's depth
    // seed, as the capture and the viewer do; the frame and the leaves. `seeded` says whether the
    // seed was used.
    Image frame(const SceneHierarchy& h, const CameraPose& pose, int width, int height, Culler& culler,
                Occluder& occluder, VisibleSet& drawn, VisibleSet& frustumVisible, OcclusionStats* stats = nullptr);
    // The occluder alone over `candidates`, which stand for a frustum culler's output (any set of
    // leaves is a valid one); the leaves it keeps.
    VisibleSet occludeOnly(const SceneHierarchy& h, const CameraPose& pose, Occluder& occluder,
                           const VisibleSet& candidates, OcclusionStats* stats = nullptr);
    // The leaves that own a pixel of the item-id frame.
    [[nodiscard]] std::vector<uint32_t> oracle(const SceneHierarchy& h, const CameraPose& pose, int width, int height);

    Scene scene;
    Renderer renderer;
    ItemIdRenderer ids;
    bool seeded = false;  // the latest frame()'s depth started from the occluder's seed

private:
    std::unique_ptr<GlContext> context_;
    RenderTarget target_;
};

// A culler by spec, bound to `h`'s hierarchy.
std::unique_ptr<Culler> culler(const std::string& spec, const SceneHierarchy& h);

}  // namespace vfc::test
