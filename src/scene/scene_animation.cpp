#include "vfc/scene/scene_animation.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vfc {

double JointMotion::at(double seconds) const {
    const double phi = double(omega) * seconds + double(phase);
    if (wave == Wave::Sine) return double(offset) + double(amplitude) * std::sin(phi);
    const double turns = phi / (2.0 * std::numbers::pi);
    return double(offset) + double(amplitude) * (turns - std::floor(turns));
}

glm::mat4 Joint::local(double seconds) const {
    glm::mat4 m = glm::translate(place, slideAxis * static_cast<float>(slide.at(seconds)));
    m = glm::rotate(m, static_cast<float>(turn.at(seconds)), turnAxis);
    return m * after;
}

void SceneAnimation::pose(double seconds, std::vector<glm::mat4>& transforms, std::vector<glm::mat4>& frames) const {
    frames.resize(joints.size());
    for (size_t j = 0; j < joints.size(); ++j) {
        const Joint& joint = joints[j];
        const glm::mat4 local = joint.local(seconds);
        // A joint validate() would refuse (a parent not before it, a transform out of range) is
        // posed as a root and writes nothing: never a read or write out of bounds.
        const bool hasParent = joint.parent >= 0 && static_cast<size_t>(joint.parent) < j;
        frames[j] = hasParent ? frames[static_cast<size_t>(joint.parent)] * local : local;
        if (joint.transform >= 0 && static_cast<size_t>(joint.transform) < transforms.size())
            transforms[static_cast<size_t>(joint.transform)] = frames[j];
    }
}

std::vector<uint32_t> SceneAnimation::animatedTransforms() const {
    std::vector<uint32_t> out;
    for (const Joint& j : joints)
        if (j.transform >= 0) out.push_back(static_cast<uint32_t>(j.transform));
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

std::optional<std::string> SceneAnimation::validate(size_t transformCount) const {
    std::vector<uint8_t> written(transformCount, 0);
    for (size_t j = 0; j < joints.size(); ++j) {
        const Joint& joint = joints[j];
        const std::string name = "joint " + std::to_string(j);
        if (joint.parent < -1 || joint.parent >= static_cast<int32_t>(j))
            return name + ": its parent does not come before it";
        if (joint.transform >= static_cast<int64_t>(transformCount)) return name + ": transform out of range";
        if (glm::length(joint.turnAxis) == 0.0f) return name + ": no turn axis";
        if (joint.transform >= 0 && written[static_cast<size_t>(joint.transform)]++)
            return name + ": a second joint writes transform " + std::to_string(joint.transform);
    }
    return std::nullopt;
}

}  // namespace vfc
