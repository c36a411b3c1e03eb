#include "app/viewer/viewer_script.h"
#include "app/cli/option_values.h"
#include "app/common/atomic_file.h"

#include "draw/submit_mode.h"

#include "app/headless/headless_options.h"
#include "app/viewer/key_map.h"
#include "camera/whole_file.h"
#include "occlusion/occluder_registry.h"
#include "vfc/cull/registry.h"
#include "vfc/cull/vfc_options.h"

#include <charconv>
#include <sstream>

namespace vfc {
namespace {

std::vector<std::string_view> splitWords(std::string_view s) {
    std::vector<std::string_view> out;
    size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
        size_t j = i;
        while (j < s.size() && s[j] != ' ' && s[j] != '\t' && s[j] != '\r') ++j;
        if (j > i) out.push_back(s.substr(i, j - i));
        i = j;
    }
    return out;
}

bool toDouble(std::string_view s, double& v) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && end == s.data() + s.size() && std::isfinite(v);
}

std::optional<bool> onOff(std::string_view s) {
    if (s == "on") return true;
    if (s == "off") return false;
    return std::nullopt;
}

struct FlagName {
    std::string_view word;
    ViewFlag flag;
};
constexpr FlagName kFlags[] = {{"panels", ViewFlag::Panels}, {"help", ViewFlag::Help},
                               {"bounds", ViewFlag::Bounds}, {"freeze", ViewFlag::Freeze},
                               {"frustum", ViewFlag::Frustum}, {"vsync", ViewFlag::Vsync},
                               {"pause", ViewFlag::Pause}, {"recording", ViewFlag::Record},
                               {"cutaway", ViewFlag::Cutaway}, {"animate", ViewFlag::Animate}};

}  // namespace

std::optional<std::string> parseScriptLine(std::string_view text, int line, std::vector<ScriptStep>& out) {
    if (const size_t hash = text.find('#'); hash != std::string_view::npos) text = text.substr(0, hash);
    const auto w = splitWords(text);
    if (w.empty()) return std::nullopt;
    const std::string_view name = w[0];
    const size_t n = w.size() - 1;  // arguments
    auto usage = [&](std::string_view form) { return "usage: " + std::string(form); };
    auto numbers = [&](size_t count, double* v) {
        if (n != count) return false;
        for (size_t i = 0; i < count; ++i)
            if (!toDouble(w[i + 1], v[i])) return false;
        return true;
    };
    ScriptStep step;
    step.line = line;
    double v[5] = {};
    if (name == "frames") {
        int frames = 0;
        const auto [end, ec] = n == 1 ? std::from_chars(w[1].data(), w[1].data() + w[1].size(), frames)
                                      : std::from_chars_result{nullptr, std::errc::invalid_argument};
        if (ec != std::errc() || end != w[1].data() + w[1].size() || frames < 1) return usage("frames N (N >= 1)");
        step.waitFrames = frames;
    } else if (name == "culler") {
        if (n != 1) return usage("culler NAME[:OPTIONS]");
        std::string error;
        if (!createCuller(w[1], error)) return error;
        step.command = cmd::Culler{std::string(w[1])};
    } else if (name == "option") {
        std::string error;
        if (n != 2 || !onOff(w[2])) return usage("option KEY on|off");
        if (w[1] == "all" || w[1] == "none" || w[1].find(',') != std::string_view::npos ||
            !parseVfcOptions(w[1], kAllVfcOptions, error))
            return error.empty() ? "unknown option '" + std::string(w[1]) + "'" : error;
        step.command = cmd::Option{std::string(w[1]), *onOff(w[2])};
    } else if (name == "bv") {
        if (n != 1 || (w[1] != "aabb" && w[1] != "obb" && w[1] != "sphere")) return usage("bv aabb|obb|sphere");
        step.command = cmd::BvKind{std::string(w[1])};
    } else if (name == "hierarchy") {
        if (n != 1 || (w[1] != "authored" && w[1] != "rebuilt")) return usage("hierarchy authored|rebuilt");
        step.command = cmd::Hierarchy{w[1] == "rebuilt" ? HierarchyKind::Rebuilt : HierarchyKind::Authored};
    } else if (name == "compare") {
        if (n != 1) return usage("compare NAME[:OPTIONS]|off");
        std::string error;
        if (w[1] != "off" && !createCuller(w[1], error)) return error;
        step.command = cmd::Compare{w[1] == "off" ? "" : std::string(w[1])};
    } else if (name == "occlusion") {
        if (n != 1) return usage("occlusion NAME[:OPTION]");
        if (auto e = occluderSpecError(w[1])) return e;
        step.command = cmd::Occlusion{std::string(w[1])};
    } else if (name == "submit") {
        if (n != 1 || !parseSubmitMode(w[1])) return usage("submit " + std::string(submitModeChoices()));
        step.command = cmd::Submit{std::string(w[1])};
    } else if (name == "camera") {
        if (!numbers(5, v)) return usage("camera PX PY PZ YAW PITCH (degrees)");
        step.command = cmd::Pose{{v[0], v[1], v[2]}, v[3], v[4]};
    } else if (name == "move") {
        if (!numbers(3, v)) return usage("move DX DY DZ (world units)");
        step.command = cmd::Move{{v[0], v[1], v[2]}};
    } else if (name == "turn") {
        if (!numbers(2, v)) return usage("turn DYAW DPITCH (degrees)");
        step.command = cmd::Turn{v[0], v[1]};
    } else if (name == "key") {
        if (n != 1) return usage("key NAME");
        if (!findKeyBinding(w[1])) return "unknown key '" + std::string(w[1]) + "' (see F1 or docs/viewer.md)";
        step.command = cmd::Key{std::string(w[1])};
    } else if (name == "record") {
        if (n >= 1 && w[1] == "start" && n == 1) step.command = cmd::RecordStart{};
        else if (n >= 1 && w[1] == "stop" && n <= 2) step.command = cmd::RecordStop{n == 2 ? std::string(w[2]) : ""};
        else return usage("record start | record stop [FILE.csv]");
    } else if (name == "play") {
        if (n > 1) return usage("play [FILE]");
        step.command = cmd::Play{n == 1 ? std::string(w[1]) : ""};
    } else if (name == "save-path") {
        if (n != 1) return usage("save-path FILE.csv");
        step.command = cmd::SavePath{std::string(w[1])};
    } else if (name == "speed" || name == "fov" || name == "near" || name == "far") {
        if (!numbers(1, v) || !(v[0] > 0)) return usage(std::string(name) + " VALUE (> 0)");
        if (name == "speed") step.command = cmd::Speed{v[0]};
        if (name == "fov") step.command = cmd::Fov{v[0]};
        if (name == "near") step.command = cmd::Near{v[0]};
        if (name == "far") step.command = cmd::Far{v[0]};
    } else if (name == "screenshot") {
        if (n < 1 || n > 2 || (n == 2 && w[2] != "nohud")) return usage("screenshot FILE.png [nohud]");
        if (!cli::endsWithIgnoringCase(w[1], ".png") && !writtenInPlace(std::string(w[1])))
            return "screenshot " + std::string(w[1]) + ": it is written as PNG; the name must end in .png";
        step.command = cmd::Screenshot{std::string(w[1]), n == 1};
        step.waitFrames = 1;
    } else if (name == "ui-layout") {
        if (n != 1) return usage("ui-layout FILE.txt");
        // No wait: `ui-layout F` then `screenshot S` describe one and the same frame.
        step.command = cmd::LayoutDump{std::string(w[1])};
    } else if (name == "overlay") {
        constexpr std::string_view modes[] = {"off", "fps", "timings", "counts"};
        for (int i = 0; i < kOverlayModeCount; ++i)
            if (n == 1 && w[1] == modes[i]) step.command = cmd::Overlay{static_cast<OverlayMode>(i)};
        if (!step.command) return usage("overlay off|fps|timings|counts");
    } else if (name == "frame") {
        step.command = cmd::FrameModel{};
    } else if (name == "home") {
        step.command = cmd::Home{};
    } else if (name == "resize") {
        int width = 0, height = 0;
        if (n != 1 || !parseResolution(w[1], width, height)) return usage("resize WxH");
        step.command = cmd::Resize{width, height};
    } else if (name == "open") {
        // The rest of the line, so that a path may contain spaces.
        const size_t at = text.find("open") + 4;
        const size_t begin = text.find_first_not_of(" \t", at), end = text.find_last_not_of(" \t\r");
        if (n < 1 || begin == std::string_view::npos) return usage("open FILE.gltf|FILE.glb|BUILTIN");
        step.command = cmd::Open{std::string(text.substr(begin, end + 1 - begin))};
    } else if (name == "wait-load") {
        if (n != 0) return usage("wait-load");
        step.waitForLoad = true;
    } else if (name == "quit") {
        step.command = cmd::Quit{};
    } else {
        for (const FlagName& f : kFlags)
            if (name == f.word) {
                if (n > 1 || (n == 1 && !onOff(w[1]))) return usage(std::string(name) + " [on|off]");
                step.command = cmd::Flag{f.flag, n == 1 ? onOff(w[1]) : std::nullopt};
            }
        if (!step.command) return "unknown command '" + std::string(name) + "'";
    }
    if (step.command || step.waitFrames || step.waitForLoad) out.push_back(std::move(step));
    return std::nullopt;
}

std::optional<std::string> readScript(const std::string& path, std::vector<ScriptStep>& out) {
    // A script is a few lines typed by hand or written by a test; 16 MiB is far beyond any.
    constexpr size_t kMaxScriptBytes = size_t{16} << 20;
    std::string text;
    if (auto error = readWholeFile(path, "script", kMaxScriptBytes, text)) return error;
    std::string_view rest = text;
    int line = 0;
    while (!rest.empty()) {
        const size_t end = rest.find('\n');
        ++line;
        if (auto e = parseScriptLine(rest.substr(0, end), line, out))
            return path + ":" + std::to_string(line) + ": " + *e;
        rest = end == std::string_view::npos ? std::string_view{} : rest.substr(end + 1);
    }
    return std::nullopt;
}

std::vector<const ScriptStep*> ScriptRunner::nextFrame(bool loading) {
    std::vector<const ScriptStep*> out;
    if (wait_ > 0) {
        --wait_;
        if (wait_ > 0) return out;
    }
    if (waitingForLoad_) {
        if (loading) return out;
        waitingForLoad_ = false;
    }
    while (next_ < steps_.size()) {
        const ScriptStep& s = steps_[next_++];
        // Checked from the next frame on: an `open` just before it is applied after this call.
        if (s.waitForLoad) {
            waitingForLoad_ = true;
            break;
        }
        if (s.command) out.push_back(&s);
        if (s.waitFrames > 0) {
            // This frame is the first of the wait.
            wait_ = s.waitFrames;
            break;
        }
    }
    return out;
}

std::string ScriptRunner::where(const ScriptStep& s) const {
    if (s.line == 0 || name_.empty()) return "";
    return name_ + ":" + std::to_string(s.line) + ": ";
}

}  // namespace vfc
