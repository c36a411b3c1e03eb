#pragma once
// What the camera controllers see of the user's input, one frame at a time. Deliberately no
// window-system types: the viewer maps its (remappable) keys and buttons onto this, and tests
// drive the controllers directly.

#include <glm/glm.hpp>

namespace vfc {

struct InputState {
    // Movement actions (default keys W S A D E Q).
    bool forward = false, back = false, left = false, right = false, up = false, down = false;
    // Modifiers: speed x4 and x0.25 in fly mode; shift + left button pans in orbit mode.
    bool shift = false, alt = false;
    bool leftButton = false, middleButton = false, rightButton = false;
    glm::dvec2 mouseDelta{0.0};  // pixels moved since the last frame, +x right, +y down
    double wheel = 0.0;          // notches scrolled since the last frame, + away from the user
    double dt = 0.0;             // seconds since the last frame
};

}  // namespace vfc
