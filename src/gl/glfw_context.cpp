#include "gl/glfw_context.h"

#include "gl/core_versions.h"
#include "gl/gl_loader.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace vfc {
namespace {
GlProc glfwProc(const char* name) { return reinterpret_cast<GlProc>(glfwGetProcAddress(name)); }
}  // namespace

std::unique_ptr<GlfwWindowContext> GlfwWindowContext::create(int width, int height, const std::string& title,
                                                             bool visible, std::string& error) {
    if (auto why = contextPreconditionError()) {
        error = "cannot open a window: " + *why;
        return nullptr;
    }
    if (!glfwInit()) {
        const char* why = nullptr;
        glfwGetError(&why);
        error = std::string("cannot open a window: ") + (why ? why : "glfwInit failed") +
                " (no display? use --headless)";
        return nullptr;
    }
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
    GLFWwindow* w = nullptr;
    const char* why = nullptr;
    for (const GlCoreVersion v : kCoreVersions) {
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, v.major);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, v.minor);
        if ((w = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr))) break;
        glfwGetError(&why);  // the last refusal's reason
    }
    if (!w) {
        error = std::string("cannot create a window with a core context from ") + kCoreVersionRange + ": " +
                (why ? why : "unknown reason");
        glfwTerminate();
        return nullptr;
    }
    std::unique_ptr<GlfwWindowContext> c(new GlfwWindowContext(w));
    if (!c->makeCurrent()) {
        error = "the window's GL context lacks GL 3.3 core entry points";
        return nullptr;
    }
    return c;
}

GlfwWindowContext::~GlfwWindowContext() {
    forgetGlFunctions(this);
    glfwDestroyWindow(window_);
    glfwTerminate();
}

bool GlfwWindowContext::makeCurrent() {
    glfwMakeContextCurrent(window_);
    return loadGlFunctions(glfwProc, this);
}

void GlfwWindowContext::swapBuffers() { glfwSwapBuffers(window_); }

}  // namespace vfc
