#include "camera/whole_file.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <poll.h>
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

// Closes the descriptor on every way out.
struct Descriptor {
    int fd;
    ~Descriptor() {
        if (fd >= 0) ::close(fd);
    }
};

}  // namespace

std::optional<std::string> readWholeFile(const std::string& fileName, std::string_view what, size_t maxBytes,
                                         std::string& text, int fifoWaitMs) {
    const std::string kind(what);
    // O_NONBLOCK: opening a FIFO that no process writes to would block until one does, forever
    // for a FIFO left over; opened this way it is waited on below, for a bounded time.
    const Descriptor d{::open(fileName.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
    if (d.fd < 0) {
        const int e = errno;
        return fileName + ": cannot open the " + kind + " (" + std::strerror(e) + ")";
    }
    struct stat st {};
    if (::fstat(d.fd, &st) != 0) {
        const int e = errno;
        return fileName + ": cannot open the " + kind + " (" + std::strerror(e) + ")";
    }
    if (S_ISDIR(st.st_mode)) return fileName + ": is a folder, not a " + kind;
    if (!S_ISREG(st.st_mode) && !S_ISFIFO(st.st_mode)) return fileName + ": is a device, not a " + kind;
    if (S_ISFIFO(st.st_mode)) {
        // A FIFO by its own name (mkfifo) may have no writer yet, and poll waits until one has
        // written or come and gone: for a while. A pipe reached through /dev/stdin or /dev/fd/N
        // (`<(vfcview gen-path ...)`) has its writer, which may take its time: as long as it does.
        struct stat link {};
        const bool named = ::lstat(fileName.c_str(), &link) == 0 && S_ISFIFO(link.st_mode);
        pollfd p{d.fd, POLLIN, 0};
        int ready = 0;
        do {
            ready = ::poll(&p, 1, named ? fifoWaitMs : -1);
        } while (ready < 0 && errno == EINTR);
        if (ready == 0)
            return fileName + ": no process wrote to the FIFO within " +
                   (fifoWaitMs % 1000 == 0 ? std::to_string(fifoWaitMs / 1000) + " s" : std::to_string(fifoWaitMs) + " ms");
        const int fl = ::fcntl(d.fd, F_GETFL);
        if (fl >= 0) ::fcntl(d.fd, F_SETFL, fl & ~O_NONBLOCK);
    }
    const std::optional<FileVersion> before = versionOf(d.fd);
    if (before && static_cast<size_t>(before->size) > maxBytes)
        return fileName + ": is larger than " + sizeText(maxBytes) + ", too large for a " + kind;
    text.clear();
    char buffer[1 << 16];
    ssize_t n = 0;
    while (true) {
        n = ::read(d.fd, buffer, sizeof buffer);
        if (n > 0) {
            if (text.size() + static_cast<size_t>(n) > maxBytes)
                return fileName + ": more than " + sizeText(maxBytes) + ", too large for a " + kind;
            text.append(buffer, static_cast<size_t>(n));
        } else if (!(n < 0 && errno == EINTR)) {
            break;
        }
    }
    const int readErrno = errno;
    const std::optional<FileVersion> after = versionOf(d.fd);
    const int statErrno = errno;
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
