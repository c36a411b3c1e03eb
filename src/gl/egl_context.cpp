// EGL backend without a window system: the device platform (GPU servers, where there is no
// OSMesa) or Mesa's surfaceless platform, the newest core version the driver gives
// (core_versions.h), rendering into an FBO.
#include "gl/gl_context.h"
#include "gl/core_versions.h"
#include "gl/gl_loader.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <algorithm>
#include <cstring>
#include <vector>

namespace vfc {
namespace {

template <typename Fn>
Fn eglProc(const char* name) {
    return reinterpret_cast<Fn>(eglGetProcAddress(name));
}

GlProc eglGlProc(const char* name) { return reinterpret_cast<GlProc>(eglGetProcAddress(name)); }

bool hasExtension(const char* list, const char* ext) {
    if (!list) return false;
    const size_t n = std::strlen(ext);
    for (const char* p = list; (p = std::strstr(p, ext)) != nullptr; p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

class EglContext final : public GlContext {
public:
    EglContext(EGLDisplay display, EGLContext context, std::string_view name)
        : display_(display), context_(context), name_(name) {}
    ~EglContext() override {
        forgetGlFunctions(this);
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
        // No eglTerminate: an EGLDisplay is one per platform and device for the whole process,
        // so terminating it here would pull it from under any other context on it. (It also
        // keeps Mesa's driver loaded, so LeakSanitizer can name what Mesa keeps.)
    }
    std::string_view backendName() const override { return name_; }
    bool makeCurrent() override {
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) return false;
        return loadGlFunctions(eglGlProc, this);
    }

private:
    EGLDisplay display_;
    EGLContext context_;
    std::string_view name_;
};

struct DisplayChoice {
    EGLDisplay display = EGL_NO_DISPLAY;
    std::string_view name;
};

// A hardware device first (GPU servers), then, unless `requireHardware`, Mesa's surfaceless
// platform, then any remaining (software) device.
DisplayChoice openDisplay(bool requireHardware, std::string& error) {
    const char* clientExts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto getPlatformDisplay = eglProc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    if (!getPlatformDisplay || !hasExtension(clientExts, "EGL_EXT_platform_base")) {
        error = "egl: EGL_EXT_platform_base is not supported";
        return {};
    }
    auto queryDevices = eglProc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    auto queryDeviceString = eglProc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
    std::vector<EGLDeviceEXT> hardware, software;
    EGLint count = 0;
    if (queryDevices && hasExtension(clientExts, "EGL_EXT_platform_device") && queryDevices(0, nullptr, &count) &&
        count > 0) {
        std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
        queryDevices(count, devices.data(), &count);
        devices.resize(static_cast<size_t>(std::max<EGLint>(count, 0)));
        for (EGLDeviceEXT d : devices) {
            const char* exts = queryDeviceString ? queryDeviceString(d, EGL_EXTENSIONS) : nullptr;
            (hasExtension(exts, "EGL_MESA_device_software") ? software : hardware).push_back(d);
        }
    }
    auto tryDevices = [&](const std::vector<EGLDeviceEXT>& list) -> EGLDisplay {
        for (EGLDeviceEXT d : list) {
            EGLDisplay dpy = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, d, nullptr);
            if (dpy != EGL_NO_DISPLAY && eglInitialize(dpy, nullptr, nullptr)) return dpy;
        }
        return EGL_NO_DISPLAY;
    };
    if (EGLDisplay dpy = tryDevices(hardware); dpy != EGL_NO_DISPLAY) return {dpy, "egl-device"};
    if (requireHardware) {
        error = "egl: no hardware EGL device";
        return {};
    }
    if (hasExtension(clientExts, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay dpy = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (dpy != EGL_NO_DISPLAY && eglInitialize(dpy, nullptr, nullptr)) return {dpy, "egl-surfaceless"};
    }
    if (EGLDisplay dpy = tryDevices(software); dpy != EGL_NO_DISPLAY) return {dpy, "egl-device-software"};
    error = "egl: neither an EGL device nor Mesa's surfaceless platform could be initialized";
    return {};
}

}  // namespace

std::unique_ptr<GlContext> createEglContext(bool requireHardware, std::string& error) {
    const DisplayChoice choice = openDisplay(requireHardware, error);
    if (choice.display == EGL_NO_DISPLAY) return nullptr;
    EGLDisplay dpy = choice.display;
    auto fail = [&error](const char* why) -> std::unique_ptr<GlContext> {
        error = std::string("egl: ") + why;
        return nullptr;
    };
    if (!hasExtension(eglQueryString(dpy, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context"))
        return fail("EGL_KHR_surfaceless_context is not supported");
    if (!eglBindAPI(EGL_OPENGL_API)) return fail("eglBindAPI(EGL_OPENGL_API) failed");
    const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    const bool haveConfig = eglChooseConfig(dpy, configAttribs, &config, 1, &configs) && configs > 0;
    const bool noConfig = hasExtension(eglQueryString(dpy, EGL_EXTENSIONS), "EGL_KHR_no_config_context");
    if (!haveConfig && !noConfig) return fail("no EGL config renders OpenGL");
    EGLContext ctx = EGL_NO_CONTEXT;
    for (const GlCoreVersion v : kCoreVersions) {
        const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, v.major, EGL_CONTEXT_MINOR_VERSION, v.minor,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
        ctx = eglCreateContext(dpy, haveConfig ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, contextAttribs);
        if (ctx != EGL_NO_CONTEXT) break;
    }
    if (ctx == EGL_NO_CONTEXT) return fail((std::string("eglCreateContext refused every core context from ") + kCoreVersionRange).c_str());
    auto c = std::make_unique<EglContext>(dpy, ctx, choice.name);
    if (!c->makeCurrent()) {
        error = "egl: the context could not be made current or lacks GL 3.3 core entry points";
        return nullptr;
    }
    return c;
}

}  // namespace vfc
