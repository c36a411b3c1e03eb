#pragma once
// Runs the benchmark plan: for each scene and camera path, culls the same fixed-step path with
// every culler spec; warm-up first, then R rounds in which every spec culls the whole path once,
// in an order rotated each round (interleaving), so that machine noise hits all of them alike.

#include "vfc/cull/culler.h"
#include "vfc/math/frustum.h"

#include <functional>
#include <string>
#include <vector>

namespace vfc {

struct VariantMeasurement {
    std::string spec;
    std::vector<double> pathMicros;   // per round: total cull time over the path
    std::vector<double> frameMicros;  // per frame, from one extra round timed frame by frame
    CullStats totals;                 // from one counting pass over the path
    std::vector<CullStats> frameCounters;  // the same pass, frame by frame
    double bindMillis = 0;   // Culler::bind on this hierarchy: the culler's own build
    int64_t bindBytes = 0;   // heap the bound culler holds (heapBytesInUse() across bind)
};

struct BenchCell {
    std::string scene;
    std::string path;  // navigation kind, or the camera-path file name
    int frames = 0;
    uint32_t nodes = 0, leaves = 0;
    uint64_t triangles = 0;
    std::vector<VariantMeasurement> variants;  // in benchSpecs() order

    [[nodiscard]] const VariantMeasurement* find(std::string_view spec) const;
};

// Culls `frames` with every spec; `progress` receives one line per finished round.
[[nodiscard]] BenchCell measureCell(const CullHierarchy& h, const std::vector<Frustum>& frames,
                                    const std::vector<std::string>& specs, int repeats,
                                    const std::function<void(const std::string&)>& progress);

// Pins the calling thread to the CPU it runs on, where the OS allows it; says what it did. The
// cullers' shared thread pool is started before, so its workers are not pinned with it.
[[nodiscard]] std::string pinCurrentThread();

[[nodiscard]] double median(std::vector<double> v);

// Bytes the allocator has handed out and not had back (small blocks and mmapped ones alike).
[[nodiscard]] int64_t heapBytesInUse();

}  // namespace vfc
