#pragma once
// GLFW input for the viewer: the continuous controls become an InputState for the camera
// controllers, key presses are queued for the key map. Callbacks are installed before ImGui's
// backend, which chains to them.

#include "camera/input_state.h"

#include <string>
#include <utility>
#include <vector>

struct GLFWwindow;

namespace vfc {

class WindowInput {
public:
    explicit WindowInput(GLFWwindow* w);
    // The controls since the last call. When ImGui wants the mouse or keyboard, those are left
    // out (typing into a panel must not fly the camera).
    [[nodiscard]] InputState poll(double dt, bool uiWantsMouse, bool uiWantsKeyboard);
    struct KeyPress {
        int key;
        bool ctrl;
    };
    // Key presses since the last call (empty while ImGui wants the keyboard).
    [[nodiscard]] std::vector<KeyPress> takeKeyPresses(bool uiWantsKeyboard);
    void releaseMouse();
    // Paths of the files dropped on the window since the last call.
    [[nodiscard]] std::vector<std::string> takeDroppedFiles();

private:
    static void onKey(GLFWwindow* w, int key, int scancode, int action, int mods);
    static void onScroll(GLFWwindow* w, double dx, double dy);
    static void onDrop(GLFWwindow* w, int count, const char** paths);
    GLFWwindow* window_;
    std::vector<KeyPress> presses_;
    std::vector<std::string> drops_;
    void (*previousDrop_)(GLFWwindow*, int, const char**) = nullptr;  // chained: whoever installed one first
    double wheel_ = 0.0;
    double lastX_ = 0.0, lastY_ = 0.0;
    bool looking_ = false;  // right button held: the cursor is captured
};

}  // namespace vfc
