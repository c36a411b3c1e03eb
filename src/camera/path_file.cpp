// Reading camera path files: whole-file I/O and the choice of format.
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "camera/path_io.h"

namespace vfc {
namespace {

bool hasOsgExtension(const std::string& fileName) {
    std::string ext = std::filesystem::path(fileName).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".path";
}

}  // namespace

std::optional<std::string> readCameraPath(const std::string& fileName, CameraPath& out) {
    std::error_code ec;
    if (std::filesystem::is_directory(fileName, ec))
        return fileName + ": is a folder, not a camera path";
    std::ifstream in(fileName, std::ios::binary);
    if (!in) return fileName + ": cannot open camera path (" + std::strerror(errno) + ")";
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) return fileName + ": read error";
    return hasOsgExtension(fileName) ? parseOsgPath(text.str(), fileName, out)
                                     : parseCsvPath(text.str(), fileName, out);
}

}  // namespace vfc
