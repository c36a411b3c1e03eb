#pragma once
// The viewer's window: GLFW (X11), the newest core version the driver gives (core_versions.h).
// Rendering goes to the default framebuffer.

#include "gl/gl_context.h"

#include <memory>
#include <string>

struct GLFWwindow;

namespace vfc {

class GlfwWindowContext final : public GlContext {
public:
    // Null with `error` set (one line) when there is no display or no suitable context.
    [[nodiscard]] static std::unique_ptr<GlfwWindowContext> create(int width, int height, const std::string& title,
                                                                   bool visible, std::string& error);
    ~GlfwWindowContext() override;
    std::string_view backendName() const override { return "glfw"; }
    bool makeCurrent() override;
    [[nodiscard]] GLFWwindow* window() const { return window_; }
    void swapBuffers();

private:
    explicit GlfwWindowContext(GLFWwindow* w) : window_(w) {}
    GLFWwindow* window_;
};

}  // namespace vfc
