#pragma once
// A per-frame watchdog for headless runs: software GL that hangs must become an error, not a
// silent CI timeout (f3d#2913). A frame that stays armed longer than the limit prints one line and
// ends the process with exit code 2 (result files are written only at the end of a run, through
// temporary files, so nothing half-written is left looking complete).

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace vfc {

class FrameWatchdog {
public:
    explicit FrameWatchdog(double limitSeconds);
    FrameWatchdog(const FrameWatchdog&) = delete;
    FrameWatchdog& operator=(const FrameWatchdog&) = delete;
    ~FrameWatchdog();

    void arm(int frame);  // a frame starts (-1 - w: warm-up frame w)
    void disarm();        // it ended

private:
    void watch();
    const std::chrono::duration<double> limit_;
    std::mutex mutex_;
    std::condition_variable wake_;
    bool armed_ = false, stop_ = false;
    int frame_ = 0;
    std::chrono::steady_clock::time_point deadline_;
    std::thread thread_;
};

}  // namespace vfc
