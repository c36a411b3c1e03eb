#pragma once
// Camera-motion classification for TR coherency (section 2.1.5), built so that it can never
// produce a wrong OUTSIDE.
//
// Frames are grouped into epochs. Within an epoch, either every step was a pure translation
// (orientation and projection bit-for-bit equal), or every step was a pure rotation about the
// same frustum axis in the same direction (position and projection bit-for-bit equal), or the
// camera did not move. Any other step, a projection change, or invalidate() starts a new epoch,
// and verdicts cached in an older epoch are never trusted.
//
// What a cached "OUTSIDE plane k by distance a" verdict (made in this epoch) proves now:
// - translation epoch: the plane moved by deltaD[k] (same normal), so the distance is a + deltaD[k];
// - rotation epoch about the view y (x) axis: the frustum stays inside the inner half-space of the
//   trailing side plane of every earlier frame of the epoch while the accumulated angle is below
//   180 deg - the opening angle between left/right (bottom/top); about the view axis, the near and
//   far planes do not move at all. Rotations are accepted as "about one axis" when the off-axis
//   part is tiny; that part moves the frustum by at most offAxis * farCornerDistance, which the
//   rotation threshold adds to the required distance.

#include "vfc/math/frustum.h"

#include <array>
#include <cstdint>

namespace vfc {

enum class MotionMode : uint8_t { Fresh, Translation, Rotation };

struct MotionFrame {
    uint32_t epoch = 1;
    MotionMode mode = MotionMode::Fresh;
    // Translation: distance now = cached normalized distance + deltaD[k]; OUTSIDE when it exceeds
    // translationThreshold[k].
    std::array<float, kPlaneCount> deltaD{};
    std::array<float, kPlaneCount> translationThreshold{};
    // INSIDE verdicts under translation: a node cached with normalized margin M (the least, over
    // the planes, of its inside distance plus that plane's deltaD at caching time) is inside every
    // plane by at least M - max_i deltaD[i] now; INSIDE while that exceeds insideThreshold.
    float maxDeltaD = 0.0f;
    float insideThreshold = 0.0f;
    // Rotation: planes whose cached OUTSIDE verdicts still hold, and the distance they need.
    uint8_t trailingPlanes = 0;
    float rotationThreshold = 0.0f;
    // Rotation: the angle turned since the epoch began, off-axis parts included (radians, an
    // upper bound). Between two frames of the epoch the frustum turned about the eye by at most
    // the difference of their angles, so a point at distance R from the eye moved by at most R
    // times that relative to every plane (frontier-aabb's bound for any plane, INSIDE included).
    double rotationAngle = 0.0;
    // Translation: the length of the path the eye travelled since the epoch began (an upper bound
    // of the distance between any two of its frames' eyes, so of how far any plane moved).
    double travelled = 0.0;
};

// What bounds a rotation epoch, from the frustum's exact planes and corners.
struct RotationBounds {
    double horizontalOpening = 0.0;  // angle between the left and right planes (radians)
    double verticalOpening = 0.0;    // between the bottom and top planes
    double farCornerDistance = 0.0;  // eye to the farthest frustum corner
};
[[nodiscard]] RotationBounds rotationBoundsOf(const Frustum& f);

class TemporalCoherence {
public:
    // Classifies the step from the previous frame to `f` and returns what the culler may trust
    // (current(), valid until the next update).
    const MotionFrame& update(const Frustum& f);
    // Starts a new epoch on the next update (scene change, moved objects, culler switch).
    void invalidate() { havePrevious_ = false; }
    [[nodiscard]] const MotionFrame& current() const { return frame_; }

    // Tolerance on the off-axis part of a rotation (radians) below which it still counts as a
    // rotation about one frustum axis.
    static constexpr double kMaxOffAxis = 1e-5;

private:
    void startEpoch(const Frustum& f);

    bool havePrevious_ = false;
    CameraPose previousPose_;
    Projection previousProjection_;
    MotionFrame frame_;
    // Epoch state.
    std::array<double, kPlaneCount> epochStartD_{};
    float epochStartSlack_ = 0.0f;
    int rotationAxis_ = -1;  // 0 = view x, 1 = view y, 2 = view z
    int rotationSign_ = 0;
    double accumulatedAngle_ = 0.0, accumulatedOffAxis_ = 0.0, accumulatedTurn_ = 0.0, travelled_ = 0.0;
};

}  // namespace vfc
