#include "cull/temporal_coherence.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace vfc {

RotationBounds rotationBoundsOf(const Frustum& f) {
    auto opening = [](const glm::dvec4& a, const glm::dvec4& b) {
        return M_PI - std::acos(std::clamp(glm::dot(glm::dvec3(a), glm::dvec3(b)), -1.0, 1.0));
    };
    RotationBounds r;
    r.horizontalOpening = opening(f.exactPlanes[kLeft], f.exactPlanes[kRight]);
    r.verticalOpening = opening(f.exactPlanes[kBottom], f.exactPlanes[kTop]);
    for (int i = 4; i < 8; ++i)  // the far corners
        r.farCornerDistance = std::max(r.farCornerDistance, glm::length(f.exactCorners[i] - f.pose.position));
    return r;
}

void TemporalCoherence::startEpoch(const Frustum& f) {
    const uint32_t next = frame_.epoch + 1;
    frame_ = MotionFrame{};
    frame_.epoch = next == 0 ? 1 : next;
    for (int i = 0; i < kPlaneCount; ++i) epochStartD_[i] = f.exactPlanes[i].w;
    epochStartSlack_ = f.slack;
    frame_.translationThreshold.fill(f.slack);
    frame_.insideThreshold = f.slack;
    rotationAxis_ = -1;
    rotationSign_ = 0;
    accumulatedAngle_ = accumulatedOffAxis_ = accumulatedTurn_ = travelled_ = 0.0;
}

const MotionFrame& TemporalCoherence::update(const Frustum& f) {
    const CameraPose& cur = f.pose;
    const bool fresh = !havePrevious_ || !(f.projection == previousProjection_);
    havePrevious_ = true;
    const CameraPose prev = previousPose_;
    previousPose_ = cur;
    previousProjection_ = f.projection;
    if (fresh) {
        startEpoch(f);
        return frame_;
    }
    const bool samePosition = prev.position == cur.position;
    const bool sameOrientation = prev.orientation == cur.orientation;
    if (samePosition && sameOrientation) {
        // No motion: every verdict of the epoch holds as it did; a fresh epoch becomes a
        // translation epoch with zero offsets.
        if (frame_.mode == MotionMode::Fresh) {
            frame_.mode = MotionMode::Translation;
            frame_.insideThreshold = *std::max_element(frame_.translationThreshold.begin(),
                                                       frame_.translationThreshold.end());
        }
        return frame_;
    }
    if (sameOrientation) {
        if (frame_.mode == MotionMode::Rotation) {
            startEpoch(f);
            return frame_;
        }
        frame_.mode = MotionMode::Translation;
        travelled_ += glm::length(cur.position - prev.position);
        frame_.travelled = travelled_ * (1.0 + 1e-12);
        const float slack = std::max(f.slack, epochStartSlack_);
        for (int i = 0; i < kPlaneCount; ++i) {
            const double delta = f.exactPlanes[i].w - epochStartD_[i];
            frame_.deltaD[i] = static_cast<float>(delta);
            // Rounding of the stored distance, the offset and their sum: a few ulps of each.
            frame_.translationThreshold[i] =
                slack + static_cast<float>(8.0 * FLT_EPSILON * (std::fabs(delta) + std::fabs(epochStartD_[i])));
        }
        frame_.maxDeltaD = *std::max_element(frame_.deltaD.begin(), frame_.deltaD.end());
        frame_.insideThreshold =
            *std::max_element(frame_.translationThreshold.begin(), frame_.translationThreshold.end()) +
            static_cast<float>(8.0 * FLT_EPSILON * std::fabs(frame_.maxDeltaD));
        return frame_;
    }
    if (!samePosition) {  // translation and rotation at once: nothing cached survives
        startEpoch(f);
        return frame_;
    }
    // Pure rotation candidate: the step in the previous camera's own frame.
    glm::dquat q = glm::conjugate(prev.orientation) * cur.orientation;
    if (q.w < 0) q = -q;
    const double v[3] = {q.x, q.y, q.z};
    int axis = 0;
    for (int a = 1; a < 3; ++a)
        if (std::fabs(v[a]) > std::fabs(v[axis])) axis = a;
    double offSq = 0;
    for (int a = 0; a < 3; ++a)
        if (a != axis) offSq += v[a] * v[a];
    const double offAxis = 2.0 * std::sqrt(offSq);  // angle of the off-axis part (upper bound)
    const double angle = 2.0 * std::atan2(std::fabs(v[axis]), q.w);
    const int sign = v[axis] > 0 ? 1 : -1;
    if (offAxis > kMaxOffAxis) {
        startEpoch(f);
        return frame_;
    }
    if (frame_.mode != MotionMode::Fresh &&
        !(frame_.mode == MotionMode::Rotation && rotationAxis_ == axis && rotationSign_ == sign)) {
        startEpoch(f);
        return frame_;
    }
    frame_.mode = MotionMode::Rotation;
    rotationAxis_ = axis;
    rotationSign_ = sign;
    accumulatedAngle_ += angle;
    accumulatedOffAxis_ += offAxis;
    // The whole step's angle (on- and off-axis together); the sum over the epoch bounds the turn
    // between any two of its frames.
    accumulatedTurn_ += 2.0 * std::atan2(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), q.w);
    frame_.rotationAngle = accumulatedTurn_ * (1.0 + 1e-12);
    const RotationBounds bounds = rotationBoundsOf(f);
    const double limit = axis == 0   ? M_PI - bounds.verticalOpening
                         : axis == 1 ? M_PI - bounds.horizontalOpening
                                     : INFINITY;
    if (accumulatedAngle_ + accumulatedOffAxis_ >= limit - 1e-6) {
        startEpoch(f);
        return frame_;
    }
    // Turning left (+y) leaves the right plane behind; pitching up (+x) leaves the bottom plane;
    // rolling keeps near and far where they are.
    if (axis == 1) frame_.trailingPlanes = uint8_t(1u << (sign > 0 ? kRight : kLeft));
    else if (axis == 0) frame_.trailingPlanes = uint8_t(1u << (sign > 0 ? kBottom : kTop));
    else frame_.trailingPlanes = uint8_t((1u << kNear) | (1u << kFar));
    const float slack = std::max(f.slack, epochStartSlack_);
    frame_.rotationThreshold = slack + static_cast<float>(accumulatedOffAxis_ * bounds.farCornerDistance * 1.001);
    return frame_;
}

}  // namespace vfc
