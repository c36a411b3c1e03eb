#pragma once
// The GL loader: every GL call in vfcview goes through glad's function pointers, loaded from the
// current context's get-proc-address. Include "glad/gl.h" (through this header) in files that make
// GL calls; never <GL/gl.h>.

#include <glad/gl.h>

#include <string>

namespace vfc {

using GlProc = void (*)();
using GlProcLoader = GlProc (*)(const char* name);

// Loads the entry points for the context `owner`, which must be current. Skips the work when
// `owner` was the last context loaded (pointers from different libraries, e.g. OSMesa's and EGL's,
// must never be mixed, so switching contexts reloads). Returns false when the context is not a
// usable GL 3.3+ context.
bool loadGlFunctions(GlProcLoader loader, const void* owner);
// Forgets `owner` (call when its context is destroyed, so a new context at the same address
// reloads).
void forgetGlFunctions(const void* owner);

// GL_VENDOR, GL_RENDERER and GL_VERSION of the current context.
struct GlInfo {
    std::string vendor, renderer, version;
    // llvmpipe / softpipe / swrast: timer queries are meaningless there (docs/toolchain.md).
    [[nodiscard]] bool softwareRenderer() const;
};
[[nodiscard]] GlInfo currentGlInfo();

}  // namespace vfc
