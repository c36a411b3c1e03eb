#include "camera/whole_file.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace vfc {
namespace {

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

std::string sizeText(size_t bytes) {
    return bytes >= (size_t{1} << 20) ? std::to_string(bytes >> 20) + " MiB" : std::to_string(bytes) + " bytes";
}

}  // namespace

std::optional<std::string> readWholeFile(const std::string& fileName, std::string_view what, size_t maxBytes,
                                         std::string& text) {
    const std::string kind(what);
    // O_NONBLOCK: opening a FIFO that no process writes to would block until one does (forever,
    // for a FIFO left over). Opened this way it reads as empty; one with a writer is read as a
    // pipe, blocking again, to its end.
    const int fd = ::open(fileName.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) return fileName + ": cannot open the " + kind + " (" + std::strerror(errno) + ")";
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        const int e = errno;
        ::close(fd);
        return fileName + ": cannot open the " + kind + " (" + std::strerror(e) + ")";
    }
    if (S_ISDIR(st.st_mode) || !(S_ISREG(st.st_mode) || S_ISFIFO(st.st_mode))) {
        ::close(fd);
        return fileName + (S_ISDIR(st.st_mode) ? ": is a folder, not a " : ": is a device, not a ") + kind;
    }
    if (S_ISFIFO(st.st_mode)) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    const std::optional<FileVersion> before = versionOf(fd);
    if (before && static_cast<size_t>(before->size) > maxBytes) {
        ::close(fd);
        return fileName + ": is larger than " + sizeText(maxBytes) + ", too large for a " + kind;
    }
    text.clear();
    char buffer[1 << 16];
    ssize_t n = 0;
    while (true) {
        n = ::read(fd, buffer, sizeof buffer);
        if (n > 0) {
            if (text.size() + static_cast<size_t>(n) > maxBytes) {
                ::close(fd);
                return fileName + ": more than " + sizeText(maxBytes) + ", too large for a " + kind;
            }
            text.append(buffer, static_cast<size_t>(n));
        } else if (!(n < 0 && errno == EINTR)) {
            break;
        }
    }
    const int readErrno = errno;
    const std::optional<FileVersion> after = versionOf(fd);
    const int statErrno = errno;
    ::close(fd);
    if (n < 0) return fileName + ": read error (" + std::strerror(readErrno) + ")";
    if (before && !after)
        return fileName + ": cannot check the " + kind + " after reading it (" + std::strerror(statErrno) + ")";
    if (before && (!sameVersion(*before, *after) || text.size() != static_cast<size_t>(before->size)))
        return fileName + ": the " + kind + " changed while it was read (" + std::to_string(before->size) +
               " bytes when opened, " + std::to_string(text.size()) +
               " read); write it under another name and rename it into place";
    return std::nullopt;
}

}  // namespace vfc
