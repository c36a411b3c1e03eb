#include "app/viewer/window_input.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace vfc {

WindowInput::WindowInput(GLFWwindow* w) : window_(w) {
    glfwSetWindowUserPointer(w, this);
    glfwSetKeyCallback(w, onKey);
    glfwSetScrollCallback(w, onScroll);
    // ImGui's GLFW backend (installed after us, chaining to our key and scroll callbacks) has no
    // drop callback; should one be there already, it still gets the drop.
    previousDrop_ = glfwSetDropCallback(w, onDrop);
    glfwGetCursorPos(w, &lastX_, &lastY_);
}

void WindowInput::onKey(GLFWwindow* w, int key, int, int action, int mods) {
    if (action != GLFW_PRESS) return;
    auto* self = static_cast<WindowInput*>(glfwGetWindowUserPointer(w));
    if (key == GLFW_KEY_ESCAPE) self->releaseMouse();
    self->presses_.push_back({key, (mods & GLFW_MOD_CONTROL) != 0});
}

void WindowInput::onScroll(GLFWwindow* w, double, double dy) {
    static_cast<WindowInput*>(glfwGetWindowUserPointer(w))->wheel_ += dy;
}

void WindowInput::onDrop(GLFWwindow* w, int count, const char** paths) {
    auto* self = static_cast<WindowInput*>(glfwGetWindowUserPointer(w));
    if (self->previousDrop_) self->previousDrop_(w, count, paths);
    for (int i = 0; i < count; ++i) self->drops_.emplace_back(paths[i]);
}

std::vector<std::string> WindowInput::takeDroppedFiles() {
    std::vector<std::string> out;
    out.swap(drops_);
    return out;
}

void WindowInput::releaseMouse() {
    looking_ = false;
    glfwSetInputMode(window_, GLFW_CURSOR, GLFW_CURSOR_NORMAL);
}

InputState WindowInput::poll(double dt, bool uiWantsMouse, bool uiWantsKeyboard) {
    InputState in;
    in.dt = dt;
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(window_, &x, &y);
    const glm::dvec2 delta(x - lastX_, y - lastY_);
    lastX_ = x;
    lastY_ = y;
    const auto button = [&](int b) { return glfwGetMouseButton(window_, b) == GLFW_PRESS; };
    // A drag that started in the 3D view keeps steering the camera even over a panel.
    const bool right = button(GLFW_MOUSE_BUTTON_RIGHT);
    if (right && !looking_ && !uiWantsMouse) {
        looking_ = true;
        glfwSetInputMode(window_, GLFW_CURSOR, GLFW_CURSOR_DISABLED);
    } else if (!right && looking_) {
        releaseMouse();
    }
    if (!uiWantsMouse || looking_) {
        in.leftButton = button(GLFW_MOUSE_BUTTON_LEFT);
        in.middleButton = button(GLFW_MOUSE_BUTTON_MIDDLE);
        in.rightButton = looking_;
        in.mouseDelta = delta;
        in.wheel = wheel_;
    }
    wheel_ = 0.0;
    if (!uiWantsKeyboard) {
        const auto key = [&](int k) { return glfwGetKey(window_, k) == GLFW_PRESS; };
        // Movement keys move only while looking (Blender/Unreal), so single-letter bindings such
        // as F, R, P stay free outside fly-look; E/Q and WASD otherwise do nothing.
        if (looking_) {
            in.forward = key(GLFW_KEY_W);
            in.back = key(GLFW_KEY_S);
            in.left = key(GLFW_KEY_A);
            in.right = key(GLFW_KEY_D);
            in.up = key(GLFW_KEY_E);
            in.down = key(GLFW_KEY_Q);
        }
        in.shift = key(GLFW_KEY_LEFT_SHIFT) || key(GLFW_KEY_RIGHT_SHIFT);
        in.alt = key(GLFW_KEY_LEFT_ALT) || key(GLFW_KEY_RIGHT_ALT);
    }
    return in;
}

std::vector<WindowInput::KeyPress> WindowInput::takeKeyPresses(bool uiWantsKeyboard) {
    std::vector<KeyPress> out;
    out.swap(presses_);
    // While looking, WASD/E/Q belong to flying; the bindings R, P, F etc. still work outside it.
    if (uiWantsKeyboard) out.clear();
    return out;
}

}  // namespace vfc
