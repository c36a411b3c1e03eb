#include "app/headless/frame_writer.h"

#include <utility>

namespace vfc {

FrameWriter::FrameWriter(size_t capacity, Work work)
    : capacity_(capacity ? capacity : 1), work_(std::move(work)), thread_([this] { run(); }) {}

FrameWriter::~FrameWriter() { finish(); }

bool FrameWriter::push(FrameJob job) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return error_ || closed_ || queue_.size() < capacity_; });
    if (error_ || closed_) return false;
    queue_.push_back(std::move(job));
    lock.unlock();
    changed_.notify_all();
    return true;
}

bool FrameWriter::finish() {
    {
        std::unique_lock lock(mutex_);
        closed_ = true;
    }
    changed_.notify_all();
    if (thread_.joinable()) thread_.join();
    return !failed();
}

bool FrameWriter::failed() const {
    std::lock_guard lock(mutex_);
    return error_.has_value();
}

std::string FrameWriter::error() const {
    std::lock_guard lock(mutex_);
    return error_.value_or(std::string());
}

void FrameWriter::run() {
    std::unique_lock lock(mutex_);
    for (;;) {
        changed_.wait(lock, [&] { return closed_ || !queue_.empty(); });
        if (queue_.empty()) return;  // closed and drained
        FrameJob job = std::move(queue_.front());
        queue_.pop_front();
        lock.unlock();
        changed_.notify_all();  // a slot is free
        auto e = work_(job);
        lock.lock();
        if (e) {
            error_ = std::move(e);
            queue_.clear();
            changed_.notify_all();
            return;
        }
    }
}

}  // namespace vfc
