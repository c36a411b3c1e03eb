#pragma once
// GPU time of a stretch of commands, from a ring of GL_TIME_ELAPSED queries read a few frames
// later (so reading never stalls the pipeline). Disabled on software GL, where the queries
// report nonsense (docs/toolchain.md): available() is false and results are never produced.

#include <array>
#include <cstdint>
#include <optional>

namespace vfc {

class GpuTimer {
public:
    GpuTimer() = default;
    GpuTimer(const GpuTimer&) = delete;
    GpuTimer& operator=(const GpuTimer&) = delete;
    ~GpuTimer();

    void init(bool enabled);  // in the current context
    [[nodiscard]] bool available() const { return enabled_; }
    void begin();
    void end();
    // The most recent finished measurement, in milliseconds. With `wait`, blocks for the query
    // just ended (headless runs, which finish every frame anyway).
    [[nodiscard]] std::optional<double> latestMs(bool wait);

private:
    static constexpr size_t kRing = 4;
    std::array<uint32_t, kRing> queries_{};
    uint64_t issued_ = 0, collected_ = 0;
    bool enabled_ = false, open_ = false;
    std::optional<double> latest_;
};

}  // namespace vfc
