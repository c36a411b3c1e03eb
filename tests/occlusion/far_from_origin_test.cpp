// Far from the world's origin the GPU's window depth is coarse: clip z and w are rounded in
// float to a few ulps of the coordinates, and z / w inherits both errors. 6.4 km out, a box 20 cm
// behind a wall 100 m away shows through it in some pixels of `none`'s frames, so an occluder
// that proved it hidden from exact depths would change those pixels. Every occluder keeps the
// frames of `none` there, byte for byte, frame after frame (its temporal state building up); and
// near the origin, where depth is fine, the same boxes are still removed.
#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include "math/splitmix64.h"
#include "occlusion/chc_occluder.h"
#include "occlusion/occluder_registry.h"
#include "occlusion_rig.h"
#include "scene/test_scene.h"

namespace vfc::test {
namespace {

// Viewpoint 0 turned away by 85 degrees (a strip of the wall at the edge of the image, none of
// the boxes: the occluders start from a history without them), then frames facing the wall, each
// moved by up to 2 m and turned by up to 3 degrees.
std::vector<CameraPose> jitteredPoses(const CameraPose& facing, int frames) {
    SplitMix64 rng(6400);
    std::vector<CameraPose> poses;
    CameraPose away = facing;
    away.orientation = glm::angleAxis(glm::radians(85.0), glm::dvec3(0, 1, 0)) * facing.orientation;
    poses.push_back(away);
    for (int i = 0; i < frames; ++i) {
        CameraPose p = facing;
        p.position += glm::dvec3(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
        const double yaw = glm::radians(rng.uniform(-3, 3)), pitch = glm::radians(rng.uniform(-3, 3));
        p.orientation = glm::angleAxis(yaw, glm::dvec3(0, 1, 0)) * facing.orientation *
                        glm::angleAxis(pitch, glm::dvec3(1, 0, 0));
        poses.push_back(p);
    }
    return poses;
}

// The frames along `poses` that differ from none's, as "SPEC frame I", every occluder's.
std::vector<std::string> framesThatDifferFromNone(Rig& rig, const std::vector<CameraPose>& poses) {
    const SceneHierarchy& h = rig.scene.authored;
    auto all = culler("none", h);
    auto none = rig.occluder("none");
    VisibleSet drawn, frustum;
    std::vector<Image> reference;
    for (const CameraPose& pose : poses) reference.push_back(rig.frame(h, pose, kWidth, kHeight, *all, *none, drawn, frustum));
    std::vector<std::string> differing;
    for (const std::string& spec : allOccluderSpecs()) {
        if (spec == "none") continue;
        auto occluder = rig.occluder(spec);
        for (size_t i = 0; i < poses.size(); ++i)
            if (rig.frame(h, poses[i], kWidth, kHeight, *all, *occluder, drawn, frustum).rgba != reference[i].rgba)
                differing.push_back(spec + " frame " + std::to_string(i));
    }
    return differing;
}

// The boxes one by one under the root (hiz tests leaves; chc++ queries them with their triangles)
// and in groups of five (chc++ queries a group with its box).
TEST(OccludersFarFromTheOrigin, KeepTheFramesOfNone) {
    for (const int perGroup : {1, 5}) {
        Rig rig(makeFarOutWallScene(6400.0f, perGroup));
        const auto poses = jitteredPoses(rig.scene.viewpoints[0].pose, 40);
        const std::vector<std::string> differing = framesThatDifferFromNone(rig, poses);
        std::string list;
        for (const std::string& d : differing) list += (list.empty() ? "" : ", ") + d;
        EXPECT_TRUE(differing.empty()) << differing.size() << " frames differ (boxes in groups of " << perGroup
                                       << "): " << list;
    }
}

// Near the origin the same scene's boxes more than 30 cm behind the wall are removed: the
// allowance for coarse depth (there, with the margin, about 20 cm at 100 m) does not stop
// occlusion where depth is fine.
TEST(OccludersFarFromTheOrigin, StillRemoveTheBoxesNearTheOrigin) {
    // Leaf 0 is the wall, leaf 1 + k box k, 5 + k cm behind it (depth-first order).
    constexpr uint32_t kFirstFarBox = 1 + 26;
    for (const int perGroup : {1, 5}) {
        Rig rig(makeFarOutWallScene(0.0f, perGroup));
        const SceneHierarchy& h = rig.scene.authored;
        const CameraPose pose = rig.scene.viewpoints[0].pose;
        VisibleSet all;
        all.addRange(0, h.bvh.leafCount());
        for (const std::string& spec : allOccluderSpecs()) {
            if (spec == "none") continue;
            auto occluder = rig.occluder(spec);
            // chc++ draws what it first sees for up to kAssumedVisibleFrames before it queries again.
            VisibleSet kept;
            for (uint32_t frame = 0; frame < ChcOccluder::kAssumedVisibleFrames + 3; ++frame)
                kept = rig.occludeOnly(h, pose, *occluder, all);
            EXPECT_TRUE(kept.contains(0)) << spec;
            for (uint32_t leaf = kFirstFarBox; leaf < h.bvh.leafCount(); ++leaf)
                EXPECT_FALSE(kept.contains(leaf)) << spec << " (boxes in groups of " << perGroup << ") kept box "
                                                  << leaf - 1;
        }
        EXPECT_TRUE(framesThatDifferFromNone(rig, jitteredPoses(rig.scene.viewpoints[0].pose, 4)).empty());
    }
}

}  // namespace
}  // namespace vfc::test
