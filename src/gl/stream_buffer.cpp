#include "gl/stream_buffer.h"

#include <algorithm>

#include "gl/gl_loader.h"

namespace vfc {
namespace {

constexpr size_t kMinimumCapacity = size_t{64} << 10;
// Offsets stay 16-byte aligned: enough for commands (4) and vertex attributes (4).
constexpr size_t kAlignment = 16;
constexpr size_t kWritesPerStorage = 4;

}  // namespace

StreamBuffer::~StreamBuffer() {
    if (buffer_) glDeleteBuffers(1, &buffer_);
}

void* StreamBuffer::map(size_t bytes, size_t& offset) {
    if (!buffer_) glGenBuffers(1, &buffer_);
    glBindBuffer(target_, buffer_);
    if (bytes > capacity_) {
        // Room for several writes of this size before the first orphaning.
        capacity_ = std::max({kWritesPerStorage * bytes, 2 * capacity_, kMinimumCapacity});
        glBufferData(target_, static_cast<GLsizeiptr>(capacity_), nullptr, GL_STREAM_DRAW);
        head_ = 0;
    } else if (head_ + bytes > capacity_) {
        glBufferData(target_, static_cast<GLsizeiptr>(capacity_), nullptr, GL_STREAM_DRAW);  // orphan
        head_ = 0;
    }
    offset = head_;
    void* p = glMapBufferRange(target_, static_cast<GLintptr>(head_), static_cast<GLsizeiptr>(bytes),
                               GL_MAP_WRITE_BIT | GL_MAP_UNSYNCHRONIZED_BIT | GL_MAP_INVALIDATE_RANGE_BIT);
    head_ = (head_ + bytes + kAlignment - 1) / kAlignment * kAlignment;
    return p;
}

void StreamBuffer::unmap() {
    glBindBuffer(target_, buffer_);
    glUnmapBuffer(target_);
    glBindBuffer(target_, 0);
}

}  // namespace vfc
