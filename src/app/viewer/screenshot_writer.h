#pragma once
// Screenshots of the window (F12, `screenshot FILE`): the back buffer as PNG, written
// atomically. An empty file name picks the next free vfcview-NNNN.png in the working folder.

#include <optional>
#include <string>

namespace vfc {

// Reads the bound read framebuffer (`width` x `height`) and writes it to `file`. Returns an error
// line naming the file, or nothing; `written` receives the path used.
[[nodiscard]] std::optional<std::string> writeScreenshot(const std::string& file, int width, int height,
                                                         std::string& written);

}  // namespace vfc
