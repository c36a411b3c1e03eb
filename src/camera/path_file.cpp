// Reading camera path files: whole-file I/O and the choice of format.
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "camera/path_io.h"

namespace vfc {
namespace {

bool hasOsgExtension(const std::string& fileName) {
    std::string ext = std::filesystem::path(fileName).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".path";
}

// What says a file changed: its size and modification time.
struct FileVersion {
    off_t size;
    timespec modified;
};

std::optional<FileVersion> versionOf(int fd) {
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;  // a pipe has no version
    return FileVersion{st.st_size, st.st_mtim};
}

bool sameVersion(const FileVersion& a, const FileVersion& b) {
    return a.size == b.size && a.modified.tv_sec == b.modified.tv_sec && a.modified.tv_nsec == b.modified.tv_nsec;
}

}  // namespace

std::optional<std::string> readCameraPath(const std::string& fileName, CameraPath& out, std::string* bytes) {
    std::error_code ec;
    if (std::filesystem::is_directory(fileName, ec))
        return fileName + ": is a folder, not a camera path";
    const int fd = ::open(fileName.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return fileName + ": cannot open camera path (" + std::strerror(errno) + ")";
    // A file written in place while it is read (a recorder still running, an editor saving) would
    // be parsed half old, half new; its size and time before and after the read tell.
    const std::optional<FileVersion> before = versionOf(fd);
    std::string text;
    char buffer[1 << 16];
    ssize_t n = 0;
    while (true) {
        n = ::read(fd, buffer, sizeof buffer);
        if (n > 0)
            text.append(buffer, static_cast<size_t>(n));
        else if (!(n < 0 && errno == EINTR))
            break;
    }
    const int readErrno = errno;
    const std::optional<FileVersion> after = versionOf(fd);
    const int statErrno = errno;
    ::close(fd);
    if (n < 0) return fileName + ": read error (" + std::strerror(readErrno) + ")";
    if (before && !after) return fileName + ": cannot check the camera path after reading it (" + std::strerror(statErrno) + ")";
    if (before && (!sameVersion(*before, *after) || text.size() != static_cast<size_t>(before->size)))
        return fileName + ": the camera path changed while it was read (" + std::to_string(before->size) + " bytes when opened, " +
               std::to_string(text.size()) + " read); write it under another name and rename it into place";
    auto error = hasOsgExtension(fileName) ? parseOsgPath(text, fileName, out) : parseCsvPath(text, fileName, out);
    if (bytes) *bytes = std::move(text);
    return error;
}

}  // namespace vfc
