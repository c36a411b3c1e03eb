#include "gl/gl_context.h"

namespace vfc {

std::optional<HeadlessBackend> parseHeadlessBackend(std::string_view name) {
    if (name == "auto") return HeadlessBackend::Auto;
    if (name == "osmesa") return HeadlessBackend::OsMesa;
    if (name == "egl") return HeadlessBackend::Egl;
    return std::nullopt;
}

std::unique_ptr<GlContext> createHeadlessContext(HeadlessBackend backend, std::string& error) {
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
