#include "gl/gpu_timer.h"

#include "gl/gl_loader.h"

namespace vfc {

GpuTimer::~GpuTimer() {
    if (queries_[0]) glDeleteQueries(static_cast<GLsizei>(kRing), queries_.data());
}

void GpuTimer::init(bool enabled) {
    enabled_ = enabled;
    if (enabled_ && !queries_[0]) glGenQueries(static_cast<GLsizei>(kRing), queries_.data());
}

void GpuTimer::begin() {
    if (!enabled_ || open_) return;
    if (issued_ - collected_ == kRing) (void)latestMs(true);  // ring full: wait for the oldest
    glBeginQuery(GL_TIME_ELAPSED, queries_[issued_ % kRing]);
    open_ = true;
}

void GpuTimer::end() {
    if (!open_) return;
    glEndQuery(GL_TIME_ELAPSED);
    open_ = false;
    ++issued_;
}

std::optional<double> GpuTimer::latestMs(bool wait) {
    while (collected_ < issued_) {
        const GLuint q = queries_[collected_ % kRing];
        if (!wait) {
            GLint ready = 0;
            glGetQueryObjectiv(q, GL_QUERY_RESULT_AVAILABLE, &ready);
            if (!ready) break;
        }
        GLuint64 ns = 0;
        glGetQueryObjectui64v(q, GL_QUERY_RESULT, &ns);
        latest_ = static_cast<double>(ns) * 1e-6;
        ++collected_;
    }
    return latest_;
}

}  // namespace vfc
