#pragma once
// Recognises a frame whose view repeats the last one bit for bit (a camera at rest), so that a
// culler can hand out the last visible set instead of culling again (frontier-aabb;
// docs/culling.md "The temporal frontier"). The view is the pose, the projection and the
// coordinate bound makeFrustum made the frustum from, and the float planes and slack the tests
// read: equal ones are the same frustum, exact planes and corners included, so every verdict a
// culler would reach on unchanged volumes, trusted or tested, is the one it reached before.

#include "vfc/math/frustum.h"
#include "vfc/scene/visible_set.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

namespace vfc {

struct RepeatedView {
    CameraPose pose;
    Projection projection;
    std::array<Plane, kPlaneCount> planes{};
    float slack = 0.0f, coordinateBound = 0.0f;
    bool havePose = false, haveRest = false;  // `pose` is the last view's; the rest too
    bool haveResult = false, haveVerdicts = false;
    VisibleSet result;              // the repeated view's visible set, kept on its second repeat
    std::vector<uint8_t> verdicts;  // and the node verdicts it was made with, when recorded

    // Whether `f` repeats the last view; remembers `f` as the last view. A changed view drops the
    // result. Only the pose is kept while it changes (every frame of a moving camera, so that
    // costs one early-out compare and a 56-byte copy); the rest once it stays, so a pause is
    // recognised from its third frame.
    bool sameView(const Frustum& f) {
        if (!havePose || !sameBits(f.pose, pose)) {
            pose = f.pose;
            havePose = true;
            haveRest = haveResult = haveVerdicts = false;
            return false;
        }
        const bool same = haveRest && sameBits(f.projection, projection) && sameBits(f.planes, planes) &&
                          sameBits(f.slack, slack) && sameBits(f.coordinateBound, coordinateBound);
        if (!same) {
            projection = f.projection;
            planes = f.planes;
            slack = f.slack;
            coordinateBound = f.coordinateBound;
            haveRest = true;
            haveResult = haveVerdicts = false;
        }
        return same;
    }
    void keep(const VisibleSet& visible, const std::vector<uint8_t>* nodeVerdicts) {
        result = visible;
        haveResult = true;
        haveVerdicts = nodeVerdicts != nullptr;
        if (nodeVerdicts) verdicts = *nodeVerdicts;
    }
    // Volumes moved, or the culler was invalidated: the next frame is culled whatever its view.
    void forget() { havePose = haveRest = haveResult = haveVerdicts = false; }

private:
    // Bit for bit (+0 and -0 differ, a NaN equals itself): what the arithmetic sees. The types
    // compared are made of floats and doubles without padding.
    template <class T>
    static bool sameBits(const T& a, const T& b) {
        return std::memcmp(&a, &b, sizeof(T)) == 0;
    }
};

static_assert(sizeof(CameraPose) == 7 * sizeof(double) && sizeof(Projection) == 6 * sizeof(double) &&
                  sizeof(Plane) == 4 * sizeof(float),
              "RepeatedView compares these bit for bit: they must have no padding");

}  // namespace vfc
