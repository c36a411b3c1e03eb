// Reading and writing camera path files (format dispatch, whole-file I/O, atomic replace).
#include "camera/path_io.h"

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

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
    if (std::filesystem::is_directory(fileName, ec)) return fileName + ": is a folder, not a camera path";
    std::ifstream in(fileName, std::ios::binary);
    if (!in) return fileName + ": cannot open camera path (" + std::strerror(errno) + ")";
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) return fileName + ": read error";
    return hasOsgExtension(fileName) ? parseOsgPath(text.str(), fileName, out)
                                     : parseCsvPath(text.str(), fileName, out);
}

std::optional<std::string> writeCsvPath(const CameraPath& path, const std::string& fileName) {
    if (auto e = pathError(path)) return fileName + ": refusing to write an invalid camera path (" + *e + ")";
    const std::string text = formatCsvPath(path);
    // Same folder as the target, so that the rename cannot cross file systems.
    const std::string temp = fileName + ".tmp";
    std::FILE* f = std::fopen(temp.c_str(), "wb");
    if (!f) return fileName + ": cannot write (" + std::strerror(errno) + ")";
    const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    const int writeErrno = errno;
    const bool closed = std::fclose(f) == 0;
    if (!written || !closed) {
        std::remove(temp.c_str());
        return fileName + ": write failed (" + std::strerror(written ? errno : writeErrno) + ")";
    }
    if (std::rename(temp.c_str(), fileName.c_str()) != 0) {
        const int renameErrno = errno;
        std::remove(temp.c_str());
        return fileName + ": cannot replace (" + std::strerror(renameErrno) + ")";
    }
    return std::nullopt;
}

}  // namespace vfc
