#pragma once
// A background writer for captured frames: the frame loop hands each finished frame over and goes
// on rendering while a single worker thread encodes and writes it, in hand-over order. The queue
// is bounded (a full queue makes the hand-over wait), so memory stays bounded. The first failure
// stops the worker: later frames are dropped, push() and finish() return false and error() says
// why (one line).

#include "gl/readback.h"

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace vfc {

struct FrameJob {
    std::string path;
    Image image;
};

class FrameWriter {
public:
    // `work` runs on the worker thread, one job at a time, in order; an error stops the writer.
    using Work = std::function<std::optional<std::string>(const FrameJob&)>;
    FrameWriter(size_t capacity, Work work);
    FrameWriter(const FrameWriter&) = delete;
    FrameWriter& operator=(const FrameWriter&) = delete;
    ~FrameWriter();  // finishes the queued jobs (unless the writer failed), then joins

    // Queues `job`, waiting while the queue is full. False (and the job dropped) once the writer
    // has failed.
    bool push(FrameJob job);
    // Waits until every queued job is done and stops the worker. False when the writer failed.
    bool finish();
    [[nodiscard]] bool failed() const;
    [[nodiscard]] std::string error() const;

private:
    void run();
    const size_t capacity_;
    const Work work_;
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<FrameJob> queue_;
    bool closed_ = false, busy_ = false;
    std::optional<std::string> error_;
    std::thread thread_;
};

}  // namespace vfc
