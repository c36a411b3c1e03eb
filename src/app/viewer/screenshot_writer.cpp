#include "app/viewer/screenshot_writer.h"

#include "app/common/atomic_file.h"
#include "gl/image_file.h"
#include "gl/readback.h"

#include <cstdio>
#include <filesystem>

namespace vfc {
namespace {

std::string nextFreeName() {
    for (int i = 1;; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "vfcview-%04d.png", i);
        if (!std::filesystem::exists(name)) return name;
    }
}

}  // namespace

std::optional<std::string> writeScreenshot(const std::string& file, int width, int height, std::string& written) {
    written = file.empty() ? nextFreeName() : file;
    if (auto e = prepareOutputFolder(written)) return e;
    const auto png = encodePng(readPixels(width, height));
    if (png.empty()) return "cannot encode " + written + " as PNG";
    return writeFileAtomically(written, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace vfc
