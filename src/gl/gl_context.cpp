#include "gl/gl_context.h"

#include <sys/resource.h>

namespace vfc {

std::optional<std::string> dataLimitError() {
    rlimit r{};
    if (getrlimit(RLIMIT_DATA, &r) != 0 || r.rlim_cur == RLIM_INFINITY || r.rlim_cur >= kGlDriverDataBytes)
        return std::nullopt;
    return "the process may use " + std::to_string(r.rlim_cur >> 20) + " MiB of data (--max-memory or ulimit -d), less than the " +
           std::to_string(kGlDriverDataBytes >> 20) + " MiB a GL driver needs to start";
}

std::optional<HeadlessBackend> parseHeadlessBackend(std::string_view name) {
    if (name == "auto") return HeadlessBackend::Auto;
    if (name == "osmesa") return HeadlessBackend::OsMesa;
    if (name == "egl") return HeadlessBackend::Egl;
    return std::nullopt;
}

std::unique_ptr<GlContext> createHeadlessContext(HeadlessBackend backend, std::string& error) {
    if (auto limit = dataLimitError()) {
        error = *limit;
        return nullptr;
    }
    switch (backend) {
        case HeadlessBackend::OsMesa: return createOsMesaContext(error);
        case HeadlessBackend::Egl: return createEglContext(false, error);
        case HeadlessBackend::Auto: break;
    }
    // A GPU wins; on a CPU machine OSMesa is the reference software path; EGL's software platform
    // is the last resort (e.g. an image with Mesa's EGL but without libOSMesa).
    std::string eglHardwareError, osmesaError, eglError;
    if (auto c = createEglContext(true, eglHardwareError)) return c;
    if (auto c = createOsMesaContext(osmesaError)) return c;
    if (auto c = createEglContext(false, eglError)) return c;
    error = "no headless GL backend could start: " + osmesaError + "; " + eglError;
    return nullptr;
}

}  // namespace vfc
