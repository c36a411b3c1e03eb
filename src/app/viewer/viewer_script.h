#pragma once
// Command scripts (`--script FILE`, docs/viewer.md "Script commands"): one command per line, `#`
// starts a comment. Commands run in order at the start of a frame; `frames N` lets N frames
// render before the next line runs, and `screenshot` captures the frame its preceding commands
// produced (so it also lets one frame render), `wait-load` holds the script while a scene opened
// with `open` is loading. The viewer exits when the script ends.

#include "ui/viewer_command.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vfc {

struct ScriptStep {
    int line = 0;                         // 1-based line in the script; 0: from the command line
    std::optional<ViewerCommand> command;  // none: only wait
    int waitFrames = 0;                   // frames to render after the command
    bool waitForLoad = false;  // `wait-load`: from the next frame, hold until no scene is loading
};

// Parses one line (without its newline). No steps for a blank or comment line. Error: one line
// without the file name ("unknown command 'x'").
[[nodiscard]] std::optional<std::string> parseScriptLine(std::string_view text, int line,
                                                         std::vector<ScriptStep>& out);

// Reads and parses a script file. Error: "FILE:LINE: reason" or "FILE: reason".
[[nodiscard]] std::optional<std::string> readScript(const std::string& path, std::vector<ScriptStep>& out);

// Steps the script executes one after the other across frames.
class ScriptRunner {
public:
    ScriptRunner() = default;
    ScriptRunner(std::string name, std::vector<ScriptStep> steps) : name_(std::move(name)), steps_(std::move(steps)) {}

    // The commands to apply before the frame about to be rendered; call once per frame with
    // whether a scene is still loading (`wait-load` holds the script while it is).
    [[nodiscard]] std::vector<const ScriptStep*> nextFrame(bool loading = false);
    [[nodiscard]] bool finished() const {
        return next_ >= steps_.size() && wait_ == 0 && !waitingForLoad_;
    }
    // Whether a script (`name`, even an empty one, which ends at once) or steps drive the viewer,
    // which then exits when they are finished.
    [[nodiscard]] bool active() const { return !name_.empty() || !steps_.empty(); }
    // "FILE:LINE: " for messages about a step's command (empty name: the command line).
    [[nodiscard]] std::string where(const ScriptStep& s) const;

private:
    std::string name_;
    std::vector<ScriptStep> steps_;
    size_t next_ = 0;
    int wait_ = 0;
    bool waitingForLoad_ = false;
};

}  // namespace vfc
