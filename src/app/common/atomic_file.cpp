#include "app/common/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fcntl.h>
#include <unistd.h>

namespace vfc {
namespace {
namespace fs = std::filesystem;

std::string tempNameFor(const std::string& path) { return path + ".tmp-" + std::to_string(::getpid()); }
}  // namespace

std::optional<std::string> writeFileAtomically(const std::string& path, std::string_view bytes) {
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
