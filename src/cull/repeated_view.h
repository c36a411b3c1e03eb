#pragma once
// Recognises a frame whose view repeats the last one bit for bit (a camera at rest), so that a
// culler can hand out the last visible set instead of culling again (frontier-aabb;
// docs/culling.md "The temporal frontier"). The float planes and the slack are all that a frame's
// tests read, so equal ones give equal verdicts on unchanged volumes.

#include "vfc/math/frustum.h"
#include "vfc/scene/visible_set.h"

#include <array>
#include <cstring>

namespace vfc {

struct RepeatedView {
    std::array<Plane, kPlaneCount> planes{};
    float slack = 0.0f;
    bool haveView = false, haveResult = false;
    VisibleSet result;  // the repeated view's visible set, kept from its second frame

    // Whether `f` repeats the last view; remembers `f` as the last view. A changed view drops the
    // result.
    bool sameView(const Frustum& f) {
        const bool same = haveView && slack == f.slack &&
                          std::memcmp(planes.data(), f.planes.data(), sizeof(planes)) == 0;
        if (!same) {
            planes = f.planes;
            slack = f.slack;
            haveView = true;
            haveResult = false;
        }
        return same;
    }
    // Volumes moved, or the culler was invalidated: the next frame is culled whatever its view.
    void forget() { haveView = haveResult = false; }
};

}  // namespace vfc
