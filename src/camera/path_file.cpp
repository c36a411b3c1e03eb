// Camera path files: whole-file reading, and the choice of format by the file's name.
#include <cctype>
#include <filesystem>

#include "camera/path_io.h"
#include "camera/whole_file.h"

namespace vfc {
namespace {

bool hasOsgExtension(const std::string& fileName) {
    std::string ext = std::filesystem::path(fileName).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".path";
}

}  // namespace

std::string formatCameraPath(const std::string& fileName, const CameraPath& path) {
    return hasOsgExtension(fileName) ? formatOsgPath(path) : formatCsvPath(path);
}

bool isOsgPathName(const std::string& fileName) { return hasOsgExtension(fileName); }

bool hasFieldOfView(const CameraPath& path) {
    for (const Keyframe& k : path.keys)
        if (k.fovY) return true;
    return false;
}

std::optional<std::string> readCameraPath(const std::string& fileName, CameraPath& out, std::string* bytes) {
    std::string text;
    if (auto error = readWholeFile(fileName, "camera path", kMaxCameraPathBytes, text)) return error;
    auto error = hasOsgExtension(fileName) ? parseOsgPath(text, fileName, out) : parseCsvPath(text, fileName, out);
    if (bytes) *bytes = std::move(text);
    return error;
}

}  // namespace vfc
