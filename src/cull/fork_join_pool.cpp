#include "cull/fork_join_pool.h"

#include <algorithm>
#include <utility>

namespace vfc {

ForkJoinPool& ForkJoinPool::shared() {
    // Never destroyed: a loop still running on another thread at exit must not find it gone.
    static ForkJoinPool* const pool = new ForkJoinPool(std::max(1u, std::thread::hardware_concurrency()) - 1);
    return *pool;
}

ForkJoinPool::ForkJoinPool(unsigned workers) {
    for (unsigned w = 0; w < workers; ++w) workers_.emplace_back([this] { workerLoop(); });
}

ForkJoinPool::~ForkJoinPool() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
}

uint32_t ForkJoinPool::work(const Loop& loop) {
    // An index is taken only while the ticket still belongs to this loop: a worker that wakes
    // after its loop ended (and the next began) takes nothing with the old loop's function.
    // Completed indices are counted once at the end: an atomic shared between cores costs about
    // a hundred nanoseconds a touch.
    uint32_t completed = 0;
    uint64_t ticket = ticket_.load(std::memory_order_acquire);
    for (;;) {
        if ((ticket >> 32) != loop.generation || static_cast<uint32_t>(ticket) >= loop.count) break;
        if (!ticket_.compare_exchange_weak(ticket, ticket + 1, std::memory_order_acq_rel)) continue;
        // A task that throws (out of memory on a worker) must not end the process from a thread
        // nobody waits on: the first exception is kept and rethrown to the caller, and the index
        // counts as done so that the loop still ends.
        try {
            loop.function(loop.context, static_cast<uint32_t>(ticket));
        } catch (...) {
            std::lock_guard lock(mutex_);
            if (!failure_) failure_ = std::current_exception();
        }
        ++completed;
        ticket = ticket_.load(std::memory_order_acquire);
    }
    if (completed && done_.fetch_add(completed, std::memory_order_acq_rel) + completed == loop.count) {
        std::lock_guard lock(mutex_);
        finished_.notify_all();
    }
    return completed;
}

namespace {

// How long a thread spins before it sleeps, in reads of an atomic (some 100 us): a sleeping
// thread takes tens of microseconds to wake on a loaded machine, more than a whole cull of a
// large scene, and cullers fork once a frame. Counted, not timed: reading the clock can be a
// system call in a virtual machine. No pause instruction: a hypervisor takes a loop of them for
// a spinning lock and deschedules the virtual CPU (measured: the fork cost 20 us a frame).
constexpr int kSpinReads = 1 << 17;

}  // namespace

void ForkJoinPool::workerLoop() {
    uint32_t seen = 0;
    for (;;) {
        // Spin a while for the next loop (its ticket carries its generation), then sleep.
        for (int i = 0; i < kSpinReads && (ticket_.load(std::memory_order_relaxed) >> 32) == seen; ++i) {
        }
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return stop_ || loop_.generation != seen; });
        if (stop_) return;
        const Loop loop = loop_;
        seen = loop.generation;
        lock.unlock();
        work(loop);
    }
}

uint32_t ForkJoinPool::run(uint32_t count, Function function, void* context) {
    if (count > 1) loopsStarted_.fetch_add(1, std::memory_order_relaxed);
    if (workers_.empty() || count <= 1) {  // nothing to share: no lock, no wake-up
        std::exception_ptr failure;        // as on the workers: every index runs, the first throw is rethrown
        for (uint32_t i = 0; i < count; ++i) {
            try {
                function(context, i);
            } catch (...) {
                if (!failure) failure = std::current_exception();
            }
        }
        if (failure) std::rethrow_exception(failure);
        return 0;
    }
    std::lock_guard serial(runMutex_);
    Loop loop;
    {
        std::lock_guard lock(mutex_);
        loop = Loop{function, context, count, loop_.generation + 1 == 0 ? 1u : loop_.generation + 1};
        loop_ = loop;
        done_.store(0, std::memory_order_relaxed);
        ticket_.store(uint64_t{loop.generation} << 32, std::memory_order_release);
    }
    wake_.notify_all();
    const uint32_t byCaller = work(loop);
    // The last indices may still run on workers: spin for them a while, then sleep.
    for (int i = 0; i < kSpinReads && done_.load(std::memory_order_acquire) != count; ++i) {
    }
    std::unique_lock lock(mutex_);
    finished_.wait(lock, [&] { return done_.load(std::memory_order_acquire) == count; });
    if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
    return count - byCaller;
}

}  // namespace vfc
