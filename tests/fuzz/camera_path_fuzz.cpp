// libFuzzer target: the camera path readers. The first byte picks CSV or OSG `.path`; the rest is
// the file's text. A path that reads must also write and read back as CSV.
#include "camera/path_io.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0) return 0;
    const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
    vfc::CameraPath path;
    const auto err = data[0] & 1 ? vfc::parseOsgPath(text, "input.path", path) : vfc::parseCsvPath(text, "input.csv", path);
    if (err || vfc::pathError(path)) return 0;
    vfc::CameraPath again;
    if (vfc::parseCsvPath(vfc::formatCsvPath(path), "again.csv", again)) std::abort();  // a path that reads writes back
    return 0;
}
