#pragma once
// A buffer rewritten every frame (the batched submission's commands and instances): each write is
// appended behind the previous ones without synchronisation, and when the buffer is full it is
// orphaned (given new storage, the old one freed once the GPU is done with it), so the CPU never
// waits for the GPU and never overwrites what a draw still reads. It grows to room for a few of the
// largest writes and never shrinks (with IndirectSubmitter's chunks: four chunks at most).

#include <cstddef>
#include <cstdint>

namespace vfc {

class StreamBuffer {
public:
    // `mapTarget`: the binding point used to map it (GL_COPY_READ_BUFFER / GL_COPY_WRITE_BUFFER), so
    // mapping disturbs no binding a draw uses; two buffers mapped at once need different targets.
    explicit StreamBuffer(uint32_t mapTarget) : target_(mapTarget) {}
    StreamBuffer(const StreamBuffer&) = delete;
    StreamBuffer& operator=(const StreamBuffer&) = delete;
    ~StreamBuffer();

    // Maps `bytes` (> 0) for writing; `offset` receives their place in the buffer. Null when GL
    // cannot map (out of memory). Every map is followed by unmap() before drawing.
    void* map(size_t bytes, size_t& offset);
    void unmap();
    [[nodiscard]] uint32_t buffer() const { return buffer_; }
    [[nodiscard]] size_t capacityBytes() const { return capacity_; }

private:
    uint32_t target_;
    uint32_t buffer_ = 0;
    size_t capacity_ = 0, head_ = 0;
};

}  // namespace vfc
