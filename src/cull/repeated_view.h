#pragma once
// Recognises a frame whose view repeats the last one bit for bit (a camera at rest), so that a
// culler can hand out the last visible set instead of culling again (frontier-aabb;
// docs/culling.md "The temporal frontier"). The float planes and the slack are all that a frame's
// tests read, so equal ones give equal verdicts on unchanged volumes.

#include "vfc/math/frustum.h"
#include "vfc/scene/visible_set.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

namespace vfc {

struct RepeatedView {
    std::array<Plane, kPlaneCount> planes{};
    float slack = 0.0f;
    bool haveView = false, haveResult = false, haveVerdicts = false;
    VisibleSet result;              // the repeated view's visible set, kept from its second frame
    std::vector<uint8_t> verdicts;  // and the node verdicts it was made with, when recorded

    // Whether `f` repeats the last view; remembers `f` as the last view. A changed view drops the
    // result.
    bool sameView(const Frustum& f) {
        const bool same = haveView && slack == f.slack &&
                          std::memcmp(planes.data(), f.planes.data(), sizeof(planes)) == 0;
        if (!same) {
            planes = f.planes;
            slack = f.slack;
            haveView = true;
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
    void forget() { haveView = haveResult = haveVerdicts = false; }
};

}  // namespace vfc
