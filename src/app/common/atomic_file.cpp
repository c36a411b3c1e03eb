#include "app/common/atomic_file.h"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace vfc {
namespace {
namespace fs = std::filesystem;

std::string tempNameFor(const std::string& path) { return path + ".tmp-" + std::to_string(::getpid()); }

std::string cannotWrite(const std::string& path, int error) { return "cannot write " + path + ": " + std::strerror(error); }

// How a path is written (atomic_file.h). A rename over a device, a FIFO or a symbolic link would
// replace it with a plain file (--timings /dev/null, run as root, used to leave /dev/null a
// regular file; -o /dev/stdout replaced the link), so:
//   Rename      a plain file or a new name: a temporary renamed into place;
//   Descriptor  this process's stdout or stderr, however named (/dev/stdout, /proc/self/fd/2):
//               written to the descriptor, at its offset, never truncated or reopened (a shell's
//               `>> log` keeps what it holds);
//   InPlace     a device, a FIFO, or a link to nothing yet: written into;
// and a folder or a block device is refused. A link to a plain file is renamed at its target.
enum class How { Rename, Descriptor, InPlace, Folder, BlockDevice };

struct Target {
    How how = How::Rename;
    std::string path;  // what to rename over: the link's target for a link to a plain file
    int fd = -1;       // How::Descriptor
};

bool sameFile(const struct stat& a, int fd) {
    struct stat b {};
    return ::fstat(fd, &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

Target targetOf(const std::string& path) {
    struct stat link {}, st {};
    if (::lstat(path.c_str(), &link) != 0) return {How::Rename, path};                      // not there yet
    if (::stat(path.c_str(), &st) != 0) return {S_ISLNK(link.st_mode) ? How::InPlace : How::Rename, path};
    for (const int fd : {STDOUT_FILENO, STDERR_FILENO})
        if (sameFile(st, fd)) return {How::Descriptor, path, fd};
    if (S_ISDIR(st.st_mode)) return {How::Folder, path};
    if (S_ISBLK(st.st_mode)) return {How::BlockDevice, path};
    if (!S_ISREG(st.st_mode)) return {How::InPlace, path};
    if (!S_ISLNK(link.st_mode)) return {How::Rename, path};
    std::error_code ec;
    const fs::path resolved = fs::canonical(path, ec);
    return ec ? Target{How::InPlace, path} : Target{How::Rename, resolved.string()};
}

std::optional<std::string> refusal(const std::string& path, How how) {
    if (how == How::Folder) return "cannot write " + path + ": is a folder";
    if (how == How::BlockDevice) return "cannot write " + path + ": is a block device";
    return std::nullopt;
}

std::optional<std::string> writeAll(const std::string& path, int fd, std::string_view bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int e = errno;
            return e == EPIPE ? "cannot write " + path + ": its reader closed it part-way" : cannotWrite(path, e);
        }
        if (n == 0) return cannotWrite(path, EIO);
        done += static_cast<size_t>(n);
    }
    return std::nullopt;
}

// A FIFO's writer cannot open it before a reader has (O_NONBLOCK: ENXIO instead of a wait
// without end), so the open is tried again until one comes, for a while: a reader started beside
// this process may well open it a moment later.
constexpr auto kWaitForReader = std::chrono::seconds(10);

std::optional<std::string> writeInPlace(const std::string& path, std::string_view bytes) {
    struct stat st {};
    const bool exists = ::stat(path.c_str(), &st) == 0;
    const int flags = O_WRONLY | O_CLOEXEC | O_NONBLOCK | (exists ? 0 : O_CREAT | O_TRUNC);
    const auto deadline = std::chrono::steady_clock::now() + kWaitForReader;
    int fd = ::open(path.c_str(), flags, 0666);
    while (fd < 0 && errno == ENXIO && exists && S_ISFIFO(st.st_mode) && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        fd = ::open(path.c_str(), flags, 0666);
    }
    if (fd < 0) {
        const int e = errno;
        if (e == ENXIO && exists && S_ISFIFO(st.st_mode))
            return "cannot write " + path + ": no process opened the FIFO to read within " +
                   std::to_string(kWaitForReader.count()) + " s";
        return cannotWrite(path, e);
    }
    const int fl = ::fcntl(fd, F_GETFL);
    if (fl >= 0) ::fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
    auto error = writeAll(path, fd, bytes);
    if (::close(fd) != 0 && !error) error = cannotWrite(path, errno);
    return error;
}

std::optional<std::string> renameIntoPlace(const std::string& shown, const std::string& path, std::string_view bytes) {
    const std::string temp = tempNameFor(path);
    std::FILE* f = std::fopen(temp.c_str(), "wb");
    if (!f) return cannotWrite(shown, errno);
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    const int writeErrno = errno;
    const bool closed = std::fclose(f) == 0;
    const int closeErrno = errno;
    if (!written || !closed) {
        std::remove(temp.c_str());
        return cannotWrite(shown, written ? closeErrno : writeErrno);
    }
    if (std::rename(temp.c_str(), path.c_str()) != 0) {
        const int e = errno;
        std::remove(temp.c_str());
        return cannotWrite(shown, e);
    }
    return std::nullopt;
}

// What is written without a rename does not need its folder: nothing when `path` is renamed into
// place (its folder is then checked), else whether it can be written.
std::optional<std::optional<std::string>> notRenamedCheck(const std::string& path) {
    const Target t = targetOf(path);
    if (auto refused = refusal(path, t.how)) return refused;
    if (t.how == How::Descriptor) return std::optional<std::string>();
    struct stat st {};
    if (t.how != How::InPlace || ::stat(path.c_str(), &st) != 0) return std::nullopt;  // a link to nothing: its folder
    if (::faccessat(AT_FDCWD, path.c_str(), W_OK, AT_EACCESS) != 0) return std::optional<std::string>(cannotWrite(path, errno));
    return std::optional<std::string>();
}

}  // namespace

bool writtenInPlace(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return false;  // a new name, or a link to nothing yet: a file
    return targetOf(path).how == How::Descriptor || S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode);
}

std::optional<std::string> writeFileAtomically(const std::string& path, std::string_view bytes) {
    const Target target = targetOf(path);
    if (auto refused = refusal(path, target.how)) return refused;
    if (target.how == How::Descriptor) return writeAll(path, target.fd, bytes);
    if (target.how == How::InPlace) return writeInPlace(path, bytes);
    return renameIntoPlace(path, target.path, bytes);
}

std::optional<std::string> prepareOutputFolder(const std::string& path) {
    if (auto notRenamed = notRenamedCheck(path)) return *notRenamed;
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
    if (!f) {
        const int e = errno;
        return "cannot write to the output folder " + (folder.empty() ? std::string(".") : folder.string()) + ": " +
               std::strerror(e);
    }
    std::fclose(f);
    std::remove(probe.c_str());
    return std::nullopt;
}

std::optional<std::string> checkOutputFolder(const std::string& path) {
    if (auto notRenamed = notRenamedCheck(path)) return *notRenamed;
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
    if (::faccessat(AT_FDCWD, existing.c_str(), W_OK | X_OK, AT_EACCESS) != 0) {
        const int e = errno;
        return what + ": " + std::strerror(e);
    }
    return std::nullopt;
}

}  // namespace vfc
