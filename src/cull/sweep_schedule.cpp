#include "cull/sweep_schedule.h"

#include "cull/translation_sweep.h"

#include <algorithm>
#include <cmath>

namespace vfc {
namespace {

// Measured on factory with vfc_walkthrough_microbench (docs/culling.md "The translation sweep"),
// in units where a node visit of the walk costs 2: an entry compared (and marked when it
// crossed) 1, a sweep frame's fixed part (its checks, the visible ranges, the copy out) 64,
// building the sweep 8 per leaf (six keys, six counting sorts: about 60 walk frames of 220 visits
// each for 3,258 leaves, SweepBuild/factory against Walkthrough/factory/translation/simd-aabb).
constexpr uint64_t kEntryCost = 1, kFrameCost = 64, kBuildCostPerLeaf = 8;
constexpr uint32_t kMaxWaitFrames = 4096;

}  // namespace

uint64_t SweepSchedule::frameCost(uint64_t compared) { return kFrameCost + kEntryCost * compared; }

uint64_t SweepSchedule::buildCost(const CullHierarchy& h) { return kBuildCostPerLeaf * uint64_t{h.leafCount()}; }

uint64_t SweepSchedule::forecastCompared(const CullHierarchy& h, const Frustum& f, double step) {
    if (h.nodeCount() == 0) return 0;
    const Aabb& root = h.aabb[0];
    const glm::dvec3 extent = (glm::dvec3(root.max) - glm::dvec3(root.min)) * 0.5;
    const double leaves = h.leafCount();
    double compared = 0.0;
    for (int p = 0; p < kPlaneCount; ++p) {
        const double span = 2.0 * glm::dot(glm::abs(glm::dvec3(f.exactPlanes[p])), extent);
        compared += TranslationSweep::kBucketLeaves + (span > 0.0 ? std::min(1.0, step / span) * leaves : leaves);
    }
    return static_cast<uint64_t>(std::ceil(compared));
}

bool SweepSchedule::shouldBuild(const CullHierarchy& h, const Frustum& f, uint64_t walkCost) {
    if (waitFrames_ > 0) --waitFrames_;
    // In general navigation every frame turns: one compare, and the frame is remembered.
    if (!have_ || !(f.pose.orientation == orientation_) || !(f.projection == projection_)) {
        have_ = true;
        orientation_ = f.pose.orientation;
        projection_ = f.projection;
        position_ = f.pose.position;
        spent_ = 0;
        return false;
    }
    const double step = glm::length(f.pose.position - position_);
    position_ = f.pose.position;
    // A camera at rest is answered by the repeated view: only frames that moved count.
    if (waitFrames_ > 0 || step == 0.0 || walkCost == 0 || !TranslationSweep::sweepable(h)) return false;
    spent_ += walkCost;
    if (2 * frameCost(forecastCompared(h, f, step)) > walkCost) return false;
    if (!buildAtOnce_ && spent_ < buildCost(h)) return false;
    excess_ = 0;
    return true;
}

bool SweepSchedule::keep(const CullHierarchy& h, uint64_t compared, uint64_t walkCost) {
    excess_ = std::max<int64_t>(0, excess_ + int64_t(frameCost(compared)) - int64_t(walkCost));
    if (excess_ <= int64_t(buildCost(h))) return true;
    waitFrames_ = waitPeriod_;
    waitPeriod_ = std::min(2 * waitPeriod_, kMaxWaitFrames);
    spent_ = 0;
    return false;
}

void SweepSchedule::forget() {
    have_ = false;
    spent_ = 0;
    excess_ = 0;
    waitFrames_ = 0;
    waitPeriod_ = 256;
}

}  // namespace vfc
