// OSMesa backend: Mesa's off-screen software context (llvmpipe), the newest core version it gives
// (core_versions.h). libOSMesa is opened at run time so that machines without it (GPU servers)
// still run the EGL backend.
#include "gl/gl_context.h"
#include "gl/core_versions.h"
#include "gl/gl_loader.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <vector>

namespace vfc {
namespace {

struct OsMesaApi {
    void* lib = nullptr;
    decltype(&OSMesaCreateContextAttribs) createContextAttribs = nullptr;
    decltype(&OSMesaDestroyContext) destroyContext = nullptr;
    decltype(&OSMesaMakeCurrent) makeCurrent = nullptr;
    decltype(&OSMesaGetProcAddress) getProcAddress = nullptr;

    // Loaded once per process and never closed: Mesa does not support being unloaded.
    static const OsMesaApi* get(std::string& error) {
        static const OsMesaApi api = load();
        if (!api.lib) error = "osmesa: cannot open libOSMesa.so.8 (install libosmesa6)";
        else if (!api.getProcAddress) error = "osmesa: libOSMesa lacks the expected entry points";
        return api.lib && api.getProcAddress ? &api : nullptr;
    }

private:
    static OsMesaApi load() {
        OsMesaApi a;
        a.lib = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
        if (!a.lib) return a;
        a.createContextAttribs =
            reinterpret_cast<decltype(createContextAttribs)>(dlsym(a.lib, "OSMesaCreateContextAttribs"));
        a.destroyContext = reinterpret_cast<decltype(destroyContext)>(dlsym(a.lib, "OSMesaDestroyContext"));
        a.makeCurrent = reinterpret_cast<decltype(makeCurrent)>(dlsym(a.lib, "OSMesaMakeCurrent"));
        a.getProcAddress = reinterpret_cast<decltype(getProcAddress)>(dlsym(a.lib, "OSMesaGetProcAddress"));
        if (!a.createContextAttribs || !a.destroyContext || !a.makeCurrent) a.getProcAddress = nullptr;
        return a;
    }
};

const OsMesaApi* g_api = nullptr;  // set before any loader call below

GlProc osmesaProc(const char* name) { return reinterpret_cast<GlProc>(g_api->getProcAddress(name)); }

class OsMesaContext final : public GlContext {
public:
    OsMesaContext(const OsMesaApi& api, OSMesaContext ctx) : api_(api), ctx_(ctx) {}
    ~OsMesaContext() override {
        forgetGlFunctions(this);
        api_.destroyContext(ctx_);
    }
    std::string_view backendName() const override { return "osmesa"; }
    bool makeCurrent() override {
        // Rendering goes to an FBO; the OSMesa buffer only has to exist.
        if (!api_.makeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kBufferSize, kBufferSize)) return false;
        g_api = &api_;
        return loadGlFunctions(osmesaProc, this);
    }

private:
    static constexpr int kBufferSize = 16;
    const OsMesaApi& api_;
    OSMesaContext ctx_;
    std::vector<unsigned char> buffer_ = std::vector<unsigned char>(kBufferSize * kBufferSize * 4);
};

}  // namespace

std::unique_ptr<GlContext> createOsMesaContext(std::string& error) {
    const OsMesaApi* api = OsMesaApi::get(error);
    if (!api) return nullptr;
    OSMesaContext ctx = nullptr;
    for (const GlCoreVersion v : kCoreVersions) {
        const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                               OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, v.major,
                               OSMESA_CONTEXT_MINOR_VERSION, v.minor, 0};
        if ((ctx = api->createContextAttribs(attribs, nullptr))) break;
    }
    if (!ctx) {
        error = std::string("osmesa: OSMesaCreateContextAttribs refused every core context from ") + kCoreVersionRange;
        return nullptr;
    }
    auto c = std::make_unique<OsMesaContext>(*api, ctx);
    if (!c->makeCurrent()) {
        error = "osmesa: the context could not be made current or lacks GL 3.3 core entry points";
        return nullptr;
    }
    return c;
}

}  // namespace vfc
