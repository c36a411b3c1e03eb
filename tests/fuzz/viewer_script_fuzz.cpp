// libFuzzer target: the viewer's script parser (`--script FILE`), line by line as readScript
// feeds it, then the runner over the steps. An error must say why.
#include "app/viewer/viewer_script.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    std::vector<vfc::ScriptStep> steps;
    int line = 0;
    for (size_t begin = 0; begin <= text.size();) {
        const size_t end = std::min(text.find('\n', begin), text.size());
        if (const auto err = vfc::parseScriptLine(text.substr(begin, end - begin), ++line, steps))
            if (err->empty()) std::abort();
        begin = end + 1;
    }
    vfc::ScriptRunner runner("fuzz", std::move(steps));
    for (int frame = 0; frame < 1000 && !runner.finished(); ++frame) (void)runner.nextFrame(frame % 3 == 0);
    return 0;
}
