#pragma once
// The viewer's key bindings (docs/viewer.md "Controls"): one table that drives key handling, the F1
// help overlay and the script's `key NAME` command. Continuous controls (WASD, mouse) are listed
// for the help text; the input mapper polls them.

#include "ui/ui_model.h"
#include "ui/viewer_command.h"

#include <optional>
#include <string_view>
#include <vector>

namespace vfc {

struct KeyBinding {
    std::string_view name;         // "F3", "Ctrl+F12", "1": what `key NAME` accepts
    int key = -1;                  // GLFW key code; -1: not a single key (help text only)
    bool ctrl = false;             // needs Ctrl held
    std::string_view description;
    std::optional<ViewerCommand> command;  // none: handled by the input mapper itself
};

[[nodiscard]] const std::vector<KeyBinding>& keyBindings();
[[nodiscard]] const KeyBinding* findKeyBinding(std::string_view name);
// The binding for a key press (GLFW key code, Ctrl state); null when the key is not bound.
[[nodiscard]] const KeyBinding* bindingForKey(int key, bool ctrl);
// The table as the help overlay shows it.
[[nodiscard]] std::vector<KeyBindingInfo> keyBindingHelp();

}  // namespace vfc
