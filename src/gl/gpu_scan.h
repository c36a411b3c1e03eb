#pragma once
// An exclusive prefix sum of a storage buffer of uints on the GPU, in place, for any length: each
// level scans blocks of kGpuScanBlock elements in shared memory and writes their totals into the
// next level's buffer, which is scanned the same way until one block remains; then each level adds
// the scanned totals back. GPU-driven culling uses it to give every surviving draw item its
// position in the per-leaf order (docs/drawing.md, "GPU-driven culling").

#include "gl/shader_program.h"

#include <cstdint>
#include <string>
#include <vector>

namespace vfc {

class GpuScan {
public:
    GpuScan() = default;
    GpuScan(const GpuScan&) = delete;
    GpuScan& operator=(const GpuScan&) = delete;
    ~GpuScan();

    // Builds the programs. False with a one-line `error`.
    bool init(std::string& error);
    // Grows the level buffers for scans of up to `count` elements.
    void reserve(uint32_t count);
    // Scans the first `count` (at most as reserved) elements of `buffer`, after the writes the
    // caller's storage barrier covers; a storage barrier follows its last pass.
    void run(uint32_t buffer, uint32_t count);
    [[nodiscard]] uint64_t bufferBytes() const { return bytes_; }

private:
    void destroy();
    ShaderProgram scan_, add_;
    int32_t scanCount_ = -1, addCount_ = -1;
    // Level k's block totals, the data level k + 1 scans; sized for the reserved count.
    std::vector<uint32_t> sums_;
    uint32_t capacity_ = 0;
    uint64_t bytes_ = 0;
};

}  // namespace vfc
