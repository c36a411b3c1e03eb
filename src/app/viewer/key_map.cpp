#include "app/viewer/key_map.h"

#include "vfc/cull/registry.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <string>

namespace vfc {
namespace {

std::vector<KeyBinding> makeBindings() {
    std::vector<KeyBinding> b = {
        {"RMB+WASD", -1, false, "fly: hold the right button to look, W/S/A/D to move", std::nullopt},
        {"E/Q", -1, false, "fly: up / down", std::nullopt},
        {"Shift/Alt", -1, false, "fly: speed x4 / x0.25", std::nullopt},
        {"Wheel", -1, false, "fly: change speed; orbit: dolly", std::nullopt},
        {"LMB/MMB", -1, false, "orbit: rotate / pan (also Shift+LMB)", std::nullopt},
        {"Tab", GLFW_KEY_TAB, false, "toggle fly / orbit", cmd::ToggleNavigation{}},
        {"F", GLFW_KEY_F, false, "frame the model", cmd::FrameModel{}},
        {"Home", GLFW_KEY_HOME, false, "reset the camera", cmd::Home{}},
        {"F1", GLFW_KEY_F1, false, "this help", cmd::Flag{ViewFlag::Help, std::nullopt}},
        {"F2", GLFW_KEY_F2, false, "stats overlay: off, fps, timings, counts", cmd::Overlay{}},
        {"F3", GLFW_KEY_F3, false, "bounding volumes coloured by result", cmd::Flag{ViewFlag::Bounds, std::nullopt}},
        {"F4", GLFW_KEY_F4, false, "freeze the culling camera, fly an observer", cmd::Flag{ViewFlag::Freeze, std::nullopt}},
        {"F5", GLFW_KEY_F5, false, "draw the frozen frustum", cmd::Flag{ViewFlag::Frustum, std::nullopt}},
        {"O", GLFW_KEY_O, false, "next occlusion stage (none, hiz, hiz:cpu, ...)", cmd::Occlusion{}},
        {"C", GLFW_KEY_C, false, "frozen: cut away what is above the culling camera's eye",
         cmd::Flag{ViewFlag::Cutaway, std::nullopt}},
        {"R", GLFW_KEY_R, false, "record a camera path (again: stop)", cmd::Flag{ViewFlag::Record, std::nullopt}},
        {"P", GLFW_KEY_P, false, "play the recorded path", cmd::Play{}},
        {"Space", GLFW_KEY_SPACE, false, "pause / resume playback and the animation", cmd::Flag{ViewFlag::Pause, std::nullopt}},
        {"M", GLFW_KEY_M, false, "move the robots, forklifts and conveyor loads (again: stop)",
         cmd::Flag{ViewFlag::Animate, std::nullopt}},
        {"V", GLFW_KEY_V, false, "vsync on / off", cmd::Flag{ViewFlag::Vsync, std::nullopt}},
        {"F12", GLFW_KEY_F12, false, "screenshot (vfcview-NNNN.png)", cmd::Screenshot{"", true}},
        {"Ctrl+F12", GLFW_KEY_F12, true, "screenshot without overlays", cmd::Screenshot{"", false}},
        {"`", GLFW_KEY_GRAVE_ACCENT, false, "hide / show all panels", cmd::Flag{ViewFlag::Panels, std::nullopt}},
        {"Esc", GLFW_KEY_ESCAPE, false, "release the mouse", std::nullopt},
    };
    // 1-9: the first nine cullers of the registry, without options.
    static std::vector<std::string> names, descriptions;  // stable storage for the string_views
    const auto& reg = cullerRegistry();
    names.reserve(9);
    descriptions.reserve(9);
    for (int i = 0; i < 9 && i < static_cast<int>(reg.size()); ++i) {
        names.push_back(std::to_string(i + 1));
        descriptions.push_back("culler " + std::string(reg[static_cast<size_t>(i)].name));
        b.push_back({names.back(), GLFW_KEY_1 + i, false, descriptions.back(),
                     cmd::Culler{std::string(reg[static_cast<size_t>(i)].name)}});
    }
    return b;
}

}  // namespace

const std::vector<KeyBinding>& keyBindings() {
    static const std::vector<KeyBinding> bindings = makeBindings();
    return bindings;
}

const KeyBinding* findKeyBinding(std::string_view name) {
    for (const KeyBinding& b : keyBindings())
        if (b.key >= 0 && b.name == name) return &b;
    return nullptr;
}

const KeyBinding* bindingForKey(int key, bool ctrl) {
    const KeyBinding* plain = nullptr;
    for (const KeyBinding& b : keyBindings()) {
        if (b.key != key) continue;
        if (b.ctrl == ctrl) return &b;
        if (!b.ctrl) plain = &b;
    }
    return plain;
}

std::vector<KeyBindingInfo> keyBindingHelp() {
    std::vector<KeyBindingInfo> out;
    for (const KeyBinding& b : keyBindings()) out.push_back({std::string(b.name), std::string(b.description)});
    return out;
}

}  // namespace vfc
