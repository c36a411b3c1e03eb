// simd-aabb-mt: on a hierarchy large enough to be cut into pieces, every frame's visible set,
// counters and verdicts equal simd-aabb's (the same test on the same nodes, only walked on
// several threads and merged); and the fork-join pool it runs on.
#include "cull/baseline_cullers.h"
#include "cull/fork_join_pool.h"
#include "cull_test_support.h"

#include <gtest/gtest.h>

#include <chrono>
#include <new>
#include <thread>

namespace vfc::test {
namespace {

// Culls `f` with both, counting, and holds the parallel culler to the single one's visible set,
// verdicts and counters; returns the single one's counters.
CullStats cullAlike(Culler& parallel, Culler& single, const Frustum& f, VisibleSet& a, VisibleSet& b) {
    std::vector<uint8_t> va, vb;
    CullStats sa, sb;
    parallel.recordVerdicts(&va);
    single.recordVerdicts(&vb);
    parallel.cull(f, a, &sa);
    single.cull(f, b, &sb);
    parallel.recordVerdicts(nullptr);
    single.recordVerdicts(nullptr);
    EXPECT_EQ(a, b);
    EXPECT_EQ(va, vb);
    for (const CullCounterColumn& c : kCullCounterColumns) EXPECT_EQ(sa.*c.field, sb.*c.field) << c.name;
    return sb;
}

// The forked walk (top walk, pieces on the pool, merge) on every frame: the registry's culler
// forks only while workers join, which on a machine whose idle cores wake slowly is rarely.
TEST(ParallelCuller, EqualsSimdAabbFrameByFrameOnALargeHierarchy) {
    Rng rng(47);
    const CullHierarchy h = randomTree(rng, 48000);
    ASSERT_GT(h.nodeCount(), 40000u) << "too small to be cut into pieces: the test would prove little";
    ForkJoinPool pool(1);  // 16 pieces and a worker whatever the machine's cores
    auto parallel = makeParallelSimdAabbCuller(&pool, ForkPolicy::AlwaysFork);
    auto single = mustCreate("simd-aabb");
    parallel->bind(h);
    single->bind(h);
    VisibleSet a, b, fast;
    uint64_t culled = 0, inside = 0;
    for (const PathStep& s : mixedPath(rng, 200)) {
        const Frustum f = mustMakeFrustum(s.pose, s.projection, h.coordinateBound);
        const CullStats sb = cullAlike(*parallel, *single, f, a, b);
        parallel->cull(f, fast, nullptr);
        ASSERT_EQ(fast, b) << "the non-counting run";
        if (HasFailure()) return;
        culled += sb.outside;
        inside += sb.inside;
    }
    EXPECT_GT(culled, 0u);
    EXPECT_GT(inside, 0u);
    EXPECT_GT(pool.loopsStarted(), 100u) << "too few of the 400 culls reached two pieces: the forked walk went untested";
}

// A fork that no worker joins (here: a pool without workers, as when they sleep through it) is
// followed by one-thread culls, and the culls on either side of the switch equal simd-aabb's.
TEST(ParallelCuller, WalksOnOneThreadForAWhileAfterAForkNoWorkerJoined) {
    Rng rng(48);
    const CullHierarchy h = randomTree(rng, 48000);
    ASSERT_GT(h.nodeCount(), 40000u);
    ForkJoinPool noWorkers(0), alwaysForked(0);
    auto parallel = makeParallelSimdAabbCuller(&noWorkers);
    auto forking = makeParallelSimdAabbCuller(&alwaysForked, ForkPolicy::AlwaysFork);
    auto single = mustCreate("simd-aabb");
    parallel->bind(h);
    forking->bind(h);
    single->bind(h);
    VisibleSet a, b, c;
    const std::vector<PathStep> path = mixedPath(rng, 100);
    for (const PathStep& s : path) {
        const Frustum f = mustMakeFrustum(s.pose, s.projection, h.coordinateBound);
        cullAlike(*parallel, *single, f, a, b);
        forking->cull(f, c, nullptr);
        ASSERT_EQ(c, b);
        if (HasFailure()) return;
    }
    // A counted fork (a cull reaching two pieces) is followed by 32 one-thread culls, the next by
    // 64: within 100 culls at most three, where the culler that always forks forked on many.
    EXPECT_GT(alwaysForked.loopsStarted(), 3u) << "the path reaches too few pieces to tell";
    EXPECT_GE(noWorkers.loopsStarted(), 1u);
    EXPECT_LE(noWorkers.loopsStarted(), 3u);
    // A new bind starts afresh: its first cull that reaches two pieces forks again.
    parallel->bind(h);
    const uint64_t before = noWorkers.loopsStarted(), forkedBefore = alwaysForked.loopsStarted();
    const Frustum first = mustMakeFrustum(path.front().pose, path.front().projection, h.coordinateBound);
    forking->cull(first, c, nullptr);
    ASSERT_EQ(alwaysForked.loopsStarted(), forkedBefore + 1) << "the path's first view reaches one piece";
    parallel->cull(first, a, nullptr);
    EXPECT_EQ(noWorkers.loopsStarted(), before + 1);
}

TEST(ForkJoinPool, ReportsTheIndicesItsWorkersRan) {
    ForkJoinPool none(0);
    auto task = [](uint32_t) {};
    EXPECT_EQ(none.forEach(16, task), 0u) << "a pool without workers runs the loop inline";
    // Each side waits (up to 5 s) in its first task until the other side has run one, so both
    // run some unless one goes unscheduled for 5 s.
    ForkJoinPool one(1);
    const std::thread::id caller = std::this_thread::get_id();
    std::atomic<uint32_t> byCaller{0}, byWorker{0};
    auto waitFor = [](const std::atomic<uint32_t>& other) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
        while (other.load() == 0 && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
    };
    auto tasks = [&](uint32_t) {
        if (std::this_thread::get_id() == caller) {
            if (byCaller.fetch_add(1) == 0) waitFor(byWorker);
        } else if (byWorker.fetch_add(1) == 0) {
            waitFor(byCaller);
        }
    };
    const uint32_t reported = one.forEach(8, tasks);
    EXPECT_EQ(byCaller.load() + byWorker.load(), 8u);
    EXPECT_EQ(reported, byWorker.load());
    EXPECT_GE(reported, 1u);
    EXPECT_LE(reported, 7u);
    EXPECT_EQ(one.loopsStarted(), 1u);
}

TEST(ForkJoinPool, RunsEveryIndexOnceLoopAfterLoop) {
    ForkJoinPool pool(3);
    EXPECT_EQ(pool.threads(), 4u);
    for (uint32_t count : {0u, 1u, 2u, 7u, 64u, 1000u}) {
        for (int round = 0; round < 50; ++round) {
            std::vector<std::atomic<int>> hits(count);
            auto task = [&](uint32_t i) { hits[i].fetch_add(1); };
            pool.forEach(count, task);
            for (uint32_t i = 0; i < count; ++i) ASSERT_EQ(hits[i].load(), 1) << "count " << count << " index " << i;
        }
    }
}

TEST(ForkJoinPool, CallersFromSeveralThreadsTakeTurns) {
    ForkJoinPool pool(2);
    std::atomic<uint64_t> sum{0};
    auto caller = [&] {
        for (int round = 0; round < 200; ++round) {
            auto task = [&](uint32_t i) { sum.fetch_add(i + 1); };
            pool.forEach(10, task);
        }
    };
    std::thread a(caller), b(caller);
    a.join();
    b.join();
    EXPECT_EQ(sum.load(), 2u * 200u * 55u);
}

TEST(ForkJoinPool, ATaskThatThrowsOnAWorkerReachesTheCaller) {
    ForkJoinPool pool(3);
    const std::thread::id caller = std::this_thread::get_id();
    for (const bool callerThrows : {false, true}) {
        std::vector<std::atomic<int>> hits(64);
        std::atomic<int> thrownOnWorkers{0};
        // Every index a worker takes throws, as an allocation failing there would. The caller's
        // indices wait (a bounded while) for a worker to have thrown, so that one surely has.
        auto task = [&](uint32_t i) {
            hits[i].fetch_add(1);
            if (std::this_thread::get_id() != caller) {
                thrownOnWorkers.fetch_add(1);
                throw std::bad_alloc();
            }
            for (int spin = 0; spin < 50000 && thrownOnWorkers.load() == 0; ++spin)  // up to 5 s
                std::this_thread::sleep_for(std::chrono::microseconds(100));
            if (callerThrows) throw std::bad_alloc();
        };
        EXPECT_THROW(pool.forEach(64, task), std::bad_alloc) << (callerThrows ? "caller throws too" : "workers throw");
        EXPECT_GT(thrownOnWorkers.load(), 0) << "no worker took an index: the test proved nothing";
        for (uint32_t i = 0; i < 64; ++i) ASSERT_EQ(hits[i].load(), 1) << "every index still runs once";
    }
    // A loop of one index runs inline, and still rethrows.
    auto one = [](uint32_t) { throw std::bad_alloc(); };
    EXPECT_THROW(pool.forEach(1, one), std::bad_alloc);
    // The pool goes on working, and a loop that throws nowhere throws nothing.
    std::atomic<int> sum{0};
    auto add = [&](uint32_t i) { sum.fetch_add(static_cast<int>(i)); };
    EXPECT_NO_THROW(pool.forEach(100, add));
    EXPECT_EQ(sum.load(), 4950);
}

}  // namespace
}  // namespace vfc::test
