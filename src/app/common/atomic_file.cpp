#include "app/common/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace vfc {
namespace {
namespace fs = std::filesystem;

std::string tempNameFor(const std::string& path) { return path + ".tmp-" + std::to_string(::getpid()); }

// How a path is written: renamed into place, or written into what is there. A rename over a
// device, a FIFO or a symbolic link would replace it with a plain file (--timings /dev/null, run
// as root, used to leave /dev/null a regular file; -o /dev/stdout replaced the link), so those
// are written into, in place: a device or FIFO is not a file that can be left half-written, and
// a link belongs to whoever made it. Block devices and folders are refused.
enum class Target { Rename, InPlace, Folder, BlockDevice };

Target targetOf(const std::string& path) {
    struct stat link {}, st {};
    if (::lstat(path.c_str(), &link) != 0) return Target::Rename;  // not there yet
    if (::stat(path.c_str(), &st) != 0) return S_ISLNK(link.st_mode) ? Target::InPlace : Target::Rename;
    if (S_ISDIR(st.st_mode)) return Target::Folder;
    if (S_ISBLK(st.st_mode)) return Target::BlockDevice;
    return S_ISREG(link.st_mode) ? Target::Rename : Target::InPlace;
}

std::optional<std::string> refusal(const std::string& path, Target t) {
    if (t == Target::Folder) return "cannot write " + path + ": is a folder";
    if (t == Target::BlockDevice) return "cannot write " + path + ": is a block device";
    return std::nullopt;
}

std::optional<std::string> writeInPlace(const std::string& path, std::string_view bytes) {
    struct stat st {};
    const bool regular = ::stat(path.c_str(), &st) != 0 || S_ISREG(st.st_mode);
    // O_NONBLOCK: a FIFO that nothing reads fails (ENXIO) instead of blocking the open forever.
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NONBLOCK | (regular ? O_CREAT | O_TRUNC : 0), 0666);
    if (fd < 0)
        return "cannot write " + path + ": " + (errno == ENXIO ? std::string("no process reads it") : std::strerror(errno));
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int e = errno;
            ::close(fd);
            return "cannot write " + path + ": " + std::strerror(e);
        }
        done += static_cast<size_t>(n);
    }
    if (::close(fd) != 0) return "cannot write " + path + ": " + std::strerror(errno);
    return std::nullopt;
}

// Whether what is at `path` is written in place and can be: then its folder does not matter. A
// link to nothing yet is judged by its folder, like a new file.
std::optional<std::optional<std::string>> inPlaceCheck(const std::string& path) {
    const Target t = targetOf(path);
    if (auto refused = refusal(path, t)) return refused;
    struct stat st {};
    if (t != Target::InPlace || ::stat(path.c_str(), &st) != 0) return std::nullopt;
    if (::faccessat(AT_FDCWD, path.c_str(), W_OK, AT_EACCESS) != 0)
        return std::optional<std::string>("cannot write " + path + ": " + std::strerror(errno));
    return std::optional<std::string>();
}

}  // namespace

std::optional<std::string> writeFileAtomically(const std::string& path, std::string_view bytes) {
    const Target target = targetOf(path);
    if (auto refused = refusal(path, target)) return refused;
    if (target == Target::InPlace) return writeInPlace(path, bytes);
    const std::string temp = tempNameFor(path);
    std::FILE* f = std::fopen(temp.c_str(), "wb");
    if (!f) return "cannot write " + path + ": " + std::strerror(errno);
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    const int writeErrno = errno;
    const bool closed = std::fclose(f) == 0;
    if (!written || !closed) {
        std::remove(temp.c_str());
        return "cannot write " + path + ": " + std::strerror(written ? errno : writeErrno);
    }
    if (std::rename(temp.c_str(), path.c_str()) != 0) {
        const int e = errno;
        std::remove(temp.c_str());
        return "cannot write " + path + ": " + std::strerror(e);
    }
    return std::nullopt;
}

std::optional<std::string> prepareOutputFolder(const std::string& path) {
    if (auto inPlace = inPlaceCheck(path)) return *inPlace;
    const fs::path folder = fs::path(path).parent_path();
    std::error_code ec;
    if (!folder.empty() && !fs::is_directory(folder, ec)) {
        fs::create_directories(folder, ec);
        if (ec || !fs::is_directory(folder))
            return "cannot create the output folder " + folder.string() + ": " +
                   (ec ? ec.message() : std::string("not a directory"));
    }
    const std::string probe = tempNameFor((folder.empty() ? fs::path(".") : folder).string() + "/.vfcview-probe");
    std::FILE* f = std::fopen(probe.c_str(), "wb");
    if (!f) return "cannot write to the output folder " + (folder.empty() ? std::string(".") : folder.string()) + ": " +
                   std::strerror(errno);
    std::fclose(f);
    std::remove(probe.c_str());
    return std::nullopt;
}

std::optional<std::string> checkOutputFolder(const std::string& path) {
    if (auto inPlace = inPlaceCheck(path)) return *inPlace;
    fs::path folder = fs::path(path).parent_path();
    if (folder.empty()) folder = ".";
    std::error_code ec;
    fs::path existing = folder;
    while (!fs::exists(existing, ec) && existing.has_parent_path() && existing.parent_path() != existing)
        existing = existing.parent_path();
    if (!fs::exists(existing, ec)) existing = ".";  // a relative path: the current folder
    const bool missing = existing != folder;
    const std::string what = (missing ? "cannot create the output folder " : "cannot write to the output folder ") + folder.string();
    if (!fs::is_directory(existing, ec)) return what + ": " + existing.string() + " is not a folder";
    // The effective ids, as the open or mkdir that follows will be judged.
    if (::faccessat(AT_FDCWD, existing.c_str(), W_OK | X_OK, AT_EACCESS) != 0) return what + ": " + std::strerror(errno);
    return std::nullopt;
}

}  // namespace vfc
