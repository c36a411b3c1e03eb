#include "app/bench/bench_runner.h"

#include "cull/fork_join_pool.h"
#include "vfc/cull/registry.h"

#include <algorithm>
#include <chrono>
#include <malloc.h>

#if defined(__SANITIZE_ADDRESS__)
// The sanitizer runtime's own count (sanitizer/allocator_interface.h, which Debian ships with clang
// only, not with g++).
extern "C" size_t __sanitizer_get_current_allocated_bytes();
#endif
#include <sched.h>
#include <stdexcept>

namespace vfc {
namespace {

using Clock = std::chrono::steady_clock;

double cullWholePath(Culler& c, const std::vector<Frustum>& frames, VisibleSet& visible) {
    c.invalidate();  // every round starts from cold temporal caches, as the first one did
    const auto t0 = Clock::now();
    for (const Frustum& f : frames) c.cull(f, visible, nullptr);
    return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

}  // namespace

const VariantMeasurement* BenchCell::find(std::string_view spec) const {
    for (const auto& v : variants)
        if (v.spec == spec) return &v;
    return nullptr;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

int64_t heapBytesInUse() {
#if defined(__SANITIZE_ADDRESS__)
    // Under AddressSanitizer its own allocator serves every malloc and glibc's statistics stay empty.
    return static_cast<int64_t>(__sanitizer_get_current_allocated_bytes());
#else
    const struct mallinfo2 m = mallinfo2();
    return static_cast<int64_t>(m.uordblks + m.hblkhd);
#endif
}

std::string pinCurrentThread() {
    // Threads inherit their creator's CPU set: the multithreaded cullers' pool is started first, so
    // that its workers keep every core while the measuring thread stays on one (without this,
    // simd-aabb-mt ran all its threads on the pinned CPU and measured 0.4-0.7x of simd-aabb).
    (void)ForkJoinPool::shared();
    const int cpu = sched_getcpu();
    if (cpu < 0) return "not pinned (sched_getcpu failed)";
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    if (sched_setaffinity(0, sizeof(set), &set) != 0) return "not pinned (sched_setaffinity refused)";
    return "pinned to CPU " + std::to_string(cpu);
}

BenchCell measureCell(const CullHierarchy& h, const std::vector<Frustum>& frames, const std::vector<std::string>& specs,
                      int repeats, const std::function<void(const std::string&)>& progress) {
    BenchCell cell;
    cell.frames = static_cast<int>(frames.size());
    cell.nodes = h.nodeCount();
    cell.leaves = h.leafCount();
    cell.triangles = h.leafTrianglePrefix.empty() ? 0 : h.leafTrianglePrefix.back();
    std::vector<std::unique_ptr<Culler>> cullers;
    for (const std::string& spec : specs) {
        std::string error;
        auto c = createCuller(spec, error);
        if (!c) throw std::runtime_error(error);
        VariantMeasurement m{spec, {}, {}, {}, {}};
        const int64_t heapBefore = heapBytesInUse();
        const auto t0 = Clock::now();
        c->bind(h);
        m.bindMillis = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        m.bindBytes = heapBytesInUse() - heapBefore;
        cullers.push_back(std::move(c));
        cell.variants.push_back(std::move(m));
    }
    VisibleSet visible;
    // Counting pass (statistics) doubles as the warm-up: caches, branch predictors, page faults.
    for (size_t v = 0; v < cullers.size(); ++v) {
        cullers[v]->invalidate();
        VariantMeasurement& m = cell.variants[v];
        m.frameCounters.resize(frames.size());
        for (size_t f = 0; f < frames.size(); ++f) {
            cullers[v]->cull(frames[f], visible, &m.frameCounters[f]);
            m.totals += m.frameCounters[f];
        }
        (void)cullWholePath(*cullers[v], frames, visible);
    }
    for (int r = 0; r < repeats; ++r) {
        for (size_t k = 0; k < cullers.size(); ++k) {
            const size_t v = (k + static_cast<size_t>(r)) % cullers.size();  // rotate the order per round
            cell.variants[v].pathMicros.push_back(cullWholePath(*cullers[v], frames, visible));
        }
        if (progress) progress("round " + std::to_string(r + 1) + "/" + std::to_string(repeats));
    }
    // One round timed frame by frame, for the per-frame plots (clock overhead included alike).
    for (size_t v = 0; v < cullers.size(); ++v) {
        cullers[v]->invalidate();
        auto& out = cell.variants[v].frameMicros;
        out.reserve(frames.size());
        for (const Frustum& f : frames) {
            const auto t0 = Clock::now();
            cullers[v]->cull(f, visible, nullptr);
            out.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
        }
    }
    return cell;
}

}  // namespace vfc
