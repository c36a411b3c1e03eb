#include "cull/sweep_schedule.h"

#include "cull/translation_sweep.h"

#include <algorithm>
#include <cmath>

namespace vfc {
namespace {

// Measured with vfc_walkthrough_microbench's BenchPath and SweepBuild (docs/culling.md "The
// translation sweep"), in units where a node visit of the walk costs 2 (about 4.4 ns hot): an
// entry compared 1, and 3 more where it crossed its plane (a leaf's mask, its bit, the ranges);
// a sweep frame's fixed part (its checks, the visible ranges, the copy out) 40, and 1 for each
// word of visibility bits read when more than a few leaves changed and the ranges are made again. Building costs 8
// a leaf with hot caches (58 us on factory, about 60 walks) and two to four times that from cold
// memory (vfcview bench's rounds; a viewer renders between two culls): 12 a leaf, measured as the
// balance between factory's long translations and random navigation's short ones, which a
// cheaper estimate built sweeps for and then lost (the sweep 0.68-0.72 of simd-aabb's time in
// translation, 0.89-0.90 in random navigation, against 0.64-0.68 and 1.04-1.09 with 8).
constexpr uint64_t kEntryCost = 1, kCrossingCost = 3, kFrameCost = 40, kBuildCostPerLeaf = 12;
constexpr uint32_t kMaxWaitFrames = 4096;

}  // namespace

uint64_t SweepSchedule::frameCost(uint64_t compared, uint64_t crossed, uint64_t rangeWords) {
    return kFrameCost + kEntryCost * compared + kCrossingCost * crossed + rangeWords;
}

uint64_t SweepSchedule::buildCost(const CullHierarchy& h) { return kBuildCostPerLeaf * uint64_t{h.leafCount()}; }

std::array<double, kPlaneCount> SweepSchedule::spans(const CullHierarchy& h, const Frustum& f) {
    std::array<double, kPlaneCount> out{};
    if (h.nodeCount() == 0) return out;
    for (int p = 0; p < kPlaneCount; ++p) out[p] = 2.0 * TranslationSweep::rootHalfSpan(h, glm::dvec3(f.exactPlanes[p]));
    return out;
}

uint64_t SweepSchedule::forecastCrossed(const CullHierarchy& h, const std::array<double, kPlaneCount>& span,
                                        double step) {
    const double leaves = h.leafCount();
    double crossed = 0.0;
    for (int p = 0; p < kPlaneCount; ++p) crossed += span[p] > 0.0 ? std::min(1.0, step / span[p]) * leaves : leaves;
    return static_cast<uint64_t>(std::ceil(crossed));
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
        haveSpans_ = false;
        return false;
    }
    const double step = glm::length(f.pose.position - position_);
    position_ = f.pose.position;
    // A camera at rest is answered by the repeated view: only frames that moved count.
    if (waitFrames_ > 0 || step == 0.0 || walkCost == 0 || !TranslationSweep::sweepable(h)) return false;
    spent_ += walkCost;
    if (!haveSpans_) {  // the normals are the run's: computed once for it
        span_ = spans(h, f);
        haveSpans_ = true;
    }
    // Each plane compares the bucket its threshold stops in, and moves what it passed over.
    const uint64_t crossed = forecastCrossed(h, span_, step);
    const uint64_t rangeWords = crossed > TranslationSweep::kMaxPatchedLeaves ? (uint64_t{h.leafCount()} + 63) / 64 : 0;
    if (frameCost(kPlaneCount * TranslationSweep::kBucketLeaves + crossed, crossed, rangeWords) >= walkCost) return false;
    if (!buildAtOnce_ && spent_ < buildCost(h)) return false;
    excess_ = 0;
    return true;
}

bool SweepSchedule::keep(const CullHierarchy& h, const SweepCounts& counts, uint64_t walkCost) {
    const uint64_t cost = frameCost(counts.compared, counts.crossedOut + counts.crossedIn, counts.rangeWords);
    excess_ = std::max<int64_t>(0, excess_ + int64_t(cost) - int64_t(walkCost));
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
