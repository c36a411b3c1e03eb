#include "gl/gl_loader.h"

namespace vfc {
namespace {
const void* g_loadedOwner = nullptr;

std::string glString(GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return s ? std::string(s) : std::string("unknown");
}
}  // namespace

bool loadGlFunctions(GlProcLoader loader, const void* owner) {
    if (owner == g_loadedOwner && owner != nullptr) return true;
    g_loadedOwner = nullptr;
    const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(loader));
    if (version == 0 || GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33) return false;
    g_loadedOwner = owner;
    return true;
}

void forgetGlFunctions(const void* owner) {
    if (owner == g_loadedOwner) g_loadedOwner = nullptr;
}

bool GlInfo::softwareRenderer() const {
    for (const char* sw : {"llvmpipe", "softpipe", "swrast", "SWR"})
        if (renderer.find(sw) != std::string::npos) return true;
    return false;
}

GlInfo currentGlInfo() { return {glString(GL_VENDOR), glString(GL_RENDERER), glString(GL_VERSION)}; }

}  // namespace vfc
