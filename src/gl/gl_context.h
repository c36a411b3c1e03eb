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

// What refuses a context before one is tried, in one line, or nothing. Mesa crashes instead of
// failing in two cases: an allocation that fails while a context is made (llvmpipe's JIT and the
// shader compiler), so a data size limited below 256 MiB (RLIMIT_DATA: `--max-memory`,
// `ulimit -d`) is refused; and a MESA_GLSL_VERSION_OVERRIDE below the 330 our shaders need
// (OSMesa in Mesa 22; EGL refuses every context). createHeadlessContext and the viewer's window
// (GlfwWindowContext::create) check it; the backend factories below do not.
[[nodiscard]] std::optional<std::string> contextPreconditionError();

// Backend factories (egl_context.cpp, osmesa_context.cpp). `requireHardware` makes the EGL
// factory accept only a non-software device.
[[nodiscard]] std::unique_ptr<GlContext> createOsMesaContext(std::string& error);
[[nodiscard]] std::unique_ptr<GlContext> createEglContext(bool requireHardware, std::string& error);

}  // namespace vfc
