#include "app/headless/frame_watchdog.h"

#include <cstdio>
#include <cstdlib>

namespace vfc {

FrameWatchdog::FrameWatchdog(double limitSeconds) : limit_(limitSeconds), thread_([this] { watch(); }) {}

FrameWatchdog::~FrameWatchdog() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

void FrameWatchdog::arm(int frame) {
    {
        std::lock_guard lock(mutex_);
        armed_ = true;
        frame_ = frame;
        deadline_ = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(limit_);
    }
    wake_.notify_all();
}

void FrameWatchdog::disarm() {
    std::lock_guard lock(mutex_);
    armed_ = false;
}

void FrameWatchdog::watch() {
    std::unique_lock lock(mutex_);
    while (!stop_) {
        if (!armed_) {
            wake_.wait(lock);
            continue;
        }
        const auto deadline = deadline_;
        if (wake_.wait_until(lock, deadline) == std::cv_status::timeout && armed_ && !stop_ && deadline_ == deadline) {
            if (frame_ >= 0)
                std::fprintf(stderr, "vfcview: frame %d took longer than %.3g s (--frame-timeout); giving up\n", frame_,
                             limit_.count());
            else  // arm(-1 - w): warm-up frame w
                std::fprintf(stderr, "vfcview: warm-up frame %d took longer than %.3g s (--frame-timeout); giving up\n",
                             -1 - frame_, limit_.count());
            std::fflush(stderr);
            std::_Exit(2);
        }
    }
}

}  // namespace vfc
