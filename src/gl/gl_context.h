#pragma once
// GL contexts behind one small interface: a GLFW window for the viewer, OSMesa and EGL for
// headless runs. Every context is 3.3+ core with the loader filled from its own get-proc-address.
// Headless contexts have no usable default framebuffer: render into a RenderTarget (an FBO), so
// OSMesa and EGL draw through exactly the same path and give the same pixels.

#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace vfc {

class GlContext {
public:
    virtual ~GlContext() = default;
    // "osmesa", "egl-device" (a GPU), "egl-surfaceless", "egl-device-software" or "glfw".
    [[nodiscard]] virtual std::string_view backendName() const = 0;
    // Makes the context current on this thread and points the loader at it. False when the
    // platform refuses.
    virtual bool makeCurrent() = 0;
};

enum class HeadlessBackend { Auto, OsMesa, Egl };

[[nodiscard]] std::optional<HeadlessBackend> parseHeadlessBackend(std::string_view name);

// Creates and makes current a headless core context, GL 3.3 or newer (the newest the driver
// gives). `Auto` takes EGL on a hardware device (a GPU server), else OSMesa, else EGL on Mesa's
// surfaceless software platform. On failure
// returns null and sets `error` to one line naming the backend and the reason.
[[nodiscard]] std::unique_ptr<GlContext> createHeadlessContext(HeadlessBackend backend, std::string& error);

// Mesa's drivers do not survive a failed allocation while a context is made (llvmpipe's JIT and
// the shader compiler crash instead of reporting it), so a process whose data size is limited
// (RLIMIT_DATA: `--max-memory`, `ulimit -d`) below what a driver maps is refused before it tries:
// one line saying so, or nothing when the limit leaves room.
inline constexpr unsigned long long kGlDriverDataBytes = 256ull << 20;
[[nodiscard]] std::optional<std::string> dataLimitError();

// The least GLSL version vfcview's shaders need (#version 330 core; the compute passes 430).
inline constexpr long kShaderGlslVersion = 330;
// Mesa's MESA_GLSL_VERSION_OVERRIDE below that version makes OSMesa (Mesa 22) crash while it
// creates a core context, and EGL refuse every one; such a setting is refused by name, in one
// line, before a context is tried. Nothing when it is unset, unreadable to Mesa, or high enough.
[[nodiscard]] std::optional<std::string> mesaOverrideError();

// Both checks above, the first that fails. createHeadlessContext and the viewer's window
// (GlfwWindowContext::create) check them; the backend factories below do not.
[[nodiscard]] std::optional<std::string> contextPreconditionError();

// Backend factories (egl_context.cpp, osmesa_context.cpp). `requireHardware` makes the EGL
// factory accept only a non-software device.
[[nodiscard]] std::unique_ptr<GlContext> createOsMesaContext(std::string& error);
[[nodiscard]] std::unique_ptr<GlContext> createEglContext(bool requireHardware, std::string& error);

}  // namespace vfc
