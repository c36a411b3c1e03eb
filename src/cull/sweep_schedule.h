#pragma once
// When frontier-aabb builds, keeps and drops its translation sweep (translation_sweep.h): a
// rent-or-buy rule with a forecast. docs/culling.md "The translation sweep".
//
// Costs are in the frontier's relative units (a node visit of the walk 2, measured with
// vfc_walkthrough_microbench on factory): walking costs what the last walk from the root visited,
// a sweep frame the entries it compares plus a fixed part, building the sweep a cost per leaf.

#include "cull/translation_sweep.h"
#include "vfc/math/frustum.h"
#include "vfc/scene/cull_hierarchy.h"

#include <array>
#include <cstdint>

namespace vfc {

class SweepSchedule {
public:
    explicit SweepSchedule(bool buildAtOnce) : buildAtOnce_(buildAtOnce) {}

    // Called on a frame without a sweep. Whether to build one for `f`: the camera has translated
    // with one orientation and projection since the last frames, walking them cost what building
    // costs (or buildAtOnce), and the frame's step forecasts sweep frames that cost less than a
    // walk. `walkCost` is what a walk costs now (0: not known yet, then never).
    bool shouldBuild(const CullHierarchy& h, const Frustum& f, uint64_t walkCost);
    // Called after each sweep frame. Whether to keep the sweep: not once its frames have cost
    // more than walking would have, by as much as building it cost. Then the schedule does not
    // build another for a while (256 frames, twice as long after each next such drop).
    bool keep(const CullHierarchy& h, const SweepCounts& counts, uint64_t walkCost);
    // Starts over (a rebind, an invalidate, volumes moved): the next steady run counts from zero.
    void forget();

    // What one sweep frame costs that compared `compared` entries, `crossed` of which changed
    // side, and read `rangeWords` visibility words to make its ranges; and what building one for
    // `h` costs.
    static uint64_t frameCost(uint64_t compared, uint64_t crossed, uint64_t rangeWords);
    static uint64_t buildCost(const CullHierarchy& h);
    // The entries a frame whose eye moved by `step` may move to the other side of their planes:
    // per plane, the leaves' share of the root's span along its normal (spans()) that the plane
    // moved across, as if the leaves were spread evenly over it. (It also compares the bucket
    // each threshold stops in.)
    static std::array<double, kPlaneCount> spans(const CullHierarchy& h, const Frustum& f);
    static uint64_t forecastCrossed(const CullHierarchy& h, const std::array<double, kPlaneCount>& span, double step);

private:
    const bool buildAtOnce_;
    bool have_ = false;  // the last frame's view, below
    glm::dquat orientation_{};
    Projection projection_{};
    glm::dvec3 position_{0.0};
    std::array<double, kPlaneCount> span_{};  // spans() for the steady run's normals
    bool haveSpans_ = false;
    uint64_t spent_ = 0;     // what walking the steady run's frames cost
    int64_t excess_ = 0;     // what the sweep's frames cost over walking, since it was built
    uint32_t waitFrames_ = 0, waitPeriod_ = 256;
};

}  // namespace vfc
