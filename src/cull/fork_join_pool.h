#pragma once
// A process-wide pool of worker threads for fork-join loops: forEach(count, task) runs task(i)
// for every i in [0, count) on the workers and the calling thread, taking indices one at a time
// (so uneven tasks balance), and returns when all are done. The standard library's threads, a
// mutex and condition variables, and a short spin before sleeping: a fork costs about 2 us, so
// callers fork only work of tens of microseconds or more (docs/culling.md "Threads").

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace vfc {

class ForkJoinPool {
public:
    // hardware_concurrency() - 1 workers (none on a single core); never destroyed.
    static ForkJoinPool& shared();

    explicit ForkJoinPool(unsigned workers);
    ~ForkJoinPool();
    ForkJoinPool(const ForkJoinPool&) = delete;
    ForkJoinPool& operator=(const ForkJoinPool&) = delete;

    // Threads a loop runs on, the caller included.
    [[nodiscard]] unsigned threads() const { return static_cast<unsigned>(workers_.size()) + 1; }

    // One shared loop at a time: a second caller waits for the first (so a task must not call
    // forEach: it would wait for itself); a loop of one index runs inline on the caller. A task
    // that throws (std::bad_alloc on a worker) does not end the process: the loop's other indices
    // still run, and the first exception is rethrown here once all are done (inline too).
    // Returns how many of the indices ran on workers: 0 when none joined before the caller had
    // taken them all (a worker that sleeps wakes in tens of microseconds, or milliseconds on a
    // virtual machine whose idle cores wake slowly), and for an inline loop.
    template <class Task>
    uint32_t forEach(uint32_t count, Task& task) {
        return run(count, [](void* context, uint32_t i) { (*static_cast<Task*>(context))(i); }, &task);
    }

    // Loops of two or more indices started so far (inline ones included).
    [[nodiscard]] uint64_t loopsStarted() const { return loopsStarted_.load(std::memory_order_relaxed); }

private:
    using Function = void (*)(void* context, uint32_t index);
    struct Loop {
        Function function = nullptr;
        void* context = nullptr;
        uint32_t count = 0;
        uint32_t generation = 0;  // 0: none yet
    };
    uint32_t run(uint32_t count, Function function, void* context);  // indices run on workers
    uint32_t work(const Loop& loop);  // takes the loop's indices until none is left; how many it ran
    void workerLoop();

    std::vector<std::thread> workers_;
    std::mutex runMutex_;  // serializes callers
    std::mutex mutex_;
    std::condition_variable wake_, finished_;
    bool stop_ = false;
    Loop loop_;                    // the current loop (under mutex_)
    std::exception_ptr failure_;   // the current loop's first exception (under mutex_)
    std::atomic<uint64_t> loopsStarted_{0};
    // The loop's generation (high 32 bits) and its next index (low 32 bits).
    // Each on a cache line of its own: the workers' spinning reads of the ticket must not slow
    // the counting of done indices.
    alignas(64) std::atomic<uint64_t> ticket_{0};
    alignas(64) std::atomic<uint32_t> done_{0};
};

}  // namespace vfc
