#include "gl/gl_context.h"

#include <sys/resource.h>

#include <cerrno>
#include <cstdlib>

namespace vfc {
namespace {

constexpr unsigned long long kGlDriverDataBytes = 256ull << 20;  // what a Mesa driver maps
constexpr long kShaderGlslVersion = 330;  // #version 330 core (the compute passes need 430)

std::optional<std::string> dataLimitError() {
    rlimit r{};
    if (getrlimit(RLIMIT_DATA, &r) != 0 || r.rlim_cur == RLIM_INFINITY || r.rlim_cur >= kGlDriverDataBytes)
        return std::nullopt;
    return "the process may use " + std::to_string(r.rlim_cur >> 20) + " MiB of data (--max-memory or ulimit -d), less than the " +
           std::to_string(kGlDriverDataBytes >> 20) + " MiB a GL driver needs to start";
}

std::optional<std::string> mesaOverrideError() {
    const char* text = std::getenv("MESA_GLSL_VERSION_OVERRIDE");
    if (!text) return std::nullopt;
    // Read as Mesa reads it: leading digits count, whatever follows ("120abc" is 120); text
    // without digits is ignored by Mesa with a warning of its own.
    char* end = nullptr;
    errno = 0;
    const long version = std::strtol(text, &end, 10);
    if (end == text || errno != 0 || version < 0 || version >= kShaderGlslVersion) return std::nullopt;
    return "MESA_GLSL_VERSION_OVERRIDE=" + std::to_string(version) + " caps GLSL below " +
           std::to_string(kShaderGlslVersion) + ", the least vfcview's shaders need (Mesa crashes making a core context with it): unset it";
}

}  // namespace

std::optional<std::string> contextPreconditionError() {
    if (auto limit = dataLimitError()) return limit;
    return mesaOverrideError();
}

std::optional<HeadlessBackend> parseHeadlessBackend(std::string_view name) {
    if (name == "auto") return HeadlessBackend::Auto;
    if (name == "osmesa") return HeadlessBackend::OsMesa;
    if (name == "egl") return HeadlessBackend::Egl;
    return std::nullopt;
}

std::unique_ptr<GlContext> createHeadlessContext(HeadlessBackend backend, std::string& error) {
    if (auto why = contextPreconditionError()) {
        error = *why;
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
