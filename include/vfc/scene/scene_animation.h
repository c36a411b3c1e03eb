#pragma once
// Rigid motion of a scene's parts over time (`--animate`): a forest of joints, each a slide along
// an axis then a turn about an axis between fixed placements, each driving the local-to-world
// transform of the parts it carries. The built-in factory scenes animate their robots (a joint
// per axis), forklifts (along their aisle) and the car bodies riding their conveyors. The
// hierarchy follows with a refit (hierarchy_refit.h); docs/culling.md "Moving objects".

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vfc {

// The animation clock's step where nothing else gives times (a repeated viewpoint, the bench's
// generated paths): frame k is at k / 30 s, the step of the committed camera paths.
inline constexpr double kAnimationStepSeconds = 1.0 / 30.0;

// offset + amplitude * wave(omega * t + phase): a sine, or a sawtooth rising from 0 to 1 over each
// period (a conveyor's load that wraps back to the start).
struct JointMotion {
    enum class Wave : uint8_t { Sine, Sawtooth };
    Wave wave = Wave::Sine;
    float offset = 0.0f, amplitude = 0.0f;
    float omega = 0.0f, phase = 0.0f;  // radians per second, radians

    [[nodiscard]] double at(double seconds) const;
};

struct Joint {
    int32_t parent = -1;        // an earlier joint, or -1: `place` is in world space
    glm::mat4 place{1.0f};      // the joint's rest frame in its parent's frame
    glm::vec3 slideAxis{1.0f, 0.0f, 0.0f};
    JointMotion slide;          // metres along slideAxis
    glm::vec3 turnAxis{0.0f, 1.0f, 0.0f};
    JointMotion turn;           // radians about turnAxis, after the slide
    glm::mat4 after{1.0f};      // fixed, after the motion
    int32_t transform = -1;     // the Scene::transforms entry this frame is written to, or -1

    // place * translate(slideAxis * slide) * rotate(turnAxis, turn) * after.
    [[nodiscard]] glm::mat4 local(double seconds) const;
};

struct SceneAnimation {
    std::vector<Joint> joints;  // every parent before its children

    [[nodiscard]] bool empty() const { return joints.empty(); }
    // Writes the frame of every joint that has a transform into `transforms` at time `seconds`.
    // `frames` is scratch (one matrix per joint), kept by the caller to avoid an allocation a frame.
    // Joints that validate() refuses are posed as roots and write nothing.
    void pose(double seconds, std::vector<glm::mat4>& transforms, std::vector<glm::mat4>& frames) const;
    // The transforms some joint writes, ascending and without repeats.
    [[nodiscard]] std::vector<uint32_t> animatedTransforms() const;
    // Empty when the joints are well formed for `transformCount` transforms, else what is wrong.
    [[nodiscard]] std::optional<std::string> validate(size_t transformCount) const;
};

}  // namespace vfc
