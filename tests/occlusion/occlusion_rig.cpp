#include "occlusion_rig.h"

#include <gtest/gtest.h>

#include "occlusion/occluder_registry.h"
#include "vfc/cull/registry.h"
#include "vfc/math/frustum.h"

namespace vfc::test {

Rig::Rig(Scene s) : scene(std::move(s)) {
    std::string error;
    context_ = createHeadlessContext(HeadlessBackend::OsMesa, error);
    EXPECT_TRUE(context_) << error;
    EXPECT_TRUE(renderer.init(scene, SubmitMode::Auto, error)) << error;
    EXPECT_TRUE(ids.init(scene, error)) << error;
}

std::unique_ptr<Occluder> Rig::occluder(const std::string& spec) {
    std::string error;
    auto o = createOccluder(spec, error);
    EXPECT_TRUE(o) << error;
    if (o) {
        EXPECT_TRUE(o->init(scene, renderer.gpu(), error)) << error;
    }
    return o;
}

Projection Rig::projection(int width, int height) const {
    const Viewpoint& vp = scene.viewpoints[0];
    return Projection::perspective(vp.fovY, double(width) / height, vp.nearDist, vp.farDist);
}

Image Rig::frame(const SceneHierarchy& h, const CameraPose& pose, int width, int height, Culler& culler,
                 Occluder& occluder, VisibleSet& drawn, VisibleSet& frustumVisible, OcclusionStats* stats) {
    std::string error;
    if (target_.width() != width || target_.height() != height) {
        EXPECT_TRUE(target_.create(width, height, error)) << error;
    }
    const Projection p = projection(width, height);
    Frustum frustum;
    EXPECT_FALSE(makeFrustum(pose, p, h.bvh.coordinateBound, frustum));
    culler.cull(frustum, frustumVisible, nullptr);
    target_.bind();
    EXPECT_TRUE(occluder.occlude({&h, pose, p, width, height}, frustumVisible, drawn, stats, error)) << error;
    DrawCounters counters;
    renderer.draw(h, drawn, pose, p, counters, occluder.depthSeed());
    seeded = counters.depthSeeded;
    return readPixels(width, height);
}

VisibleSet Rig::occludeOnly(const SceneHierarchy& h, const CameraPose& pose, Occluder& occluder,
                            const VisibleSet& candidates, OcclusionStats* stats) {
    std::string error;
    VisibleSet drawn;
    EXPECT_TRUE(
        occluder.occlude({&h, pose, projection(kWidth, kHeight), kWidth, kHeight}, candidates, drawn, stats, error))
        << error;
    return drawn;
}

std::vector<uint32_t> Rig::oracle(const SceneHierarchy& h, const CameraPose& pose, int width, int height) {
    std::string error;
    ItemIdFrame f;
    EXPECT_TRUE(ids.render(h, pose, projection(width, height), width, height, f, error)) << error;
    return f.visibleLeaves;
}

std::unique_ptr<Culler> culler(const std::string& spec, const SceneHierarchy& h) {
    std::string error;
    auto c = createCuller(spec, error);
    EXPECT_TRUE(c) << error;
    if (c) c->bind(h.bvh);
    return c;
}

}  // namespace vfc::test
