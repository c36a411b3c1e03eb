#include "app/common/distinct_files.h"

#include <filesystem>
#include <vector>

#include <sys/stat.h>

namespace vfc {
namespace {
namespace fs = std::filesystem;

// What a path names: a file that exists by device and inode, a new one by its resolved path;
// nothing for what is written in place or cannot be a file (a device, a FIFO, a folder), or a
// path that cannot be resolved.
struct Identity {
    dev_t device = 0;
    ino_t inode = 0;
    fs::path path;  // for a file that does not exist yet
    bool operator==(const Identity&) const = default;
};

std::optional<Identity> identityOf(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) {
        if (!S_ISREG(st.st_mode)) return std::nullopt;
        return Identity{st.st_dev, st.st_ino, {}};
    }
    std::error_code ec;
    const fs::path absolute = fs::absolute(path, ec);
    if (ec) return std::nullopt;
    const fs::path resolved = fs::weakly_canonical(absolute, ec);
    if (ec) return std::nullopt;
    return Identity{0, 0, resolved};
}

}  // namespace

std::optional<std::string> collidingFiles(std::span<const NamedFile> inputs, std::span<const NamedFile> outputs) {
    struct Seen {
        const NamedFile* file;
        Identity identity;
        bool output;
    };
    std::vector<Seen> seen;
    const auto add = [&seen](const NamedFile& f, bool output) -> std::optional<std::string> {
        if (f.path.empty()) return std::nullopt;
        const auto id = identityOf(f.path);
        if (!id) return std::nullopt;
        for (const Seen& s : seen)
            if (s.identity == *id)
                return f.option + " " + f.path + (s.output ? " is also where " + s.file->option + " writes"
                                                           : " is also the " + s.file->option + " it reads");
        seen.push_back({&f, *id, output});
        return std::nullopt;
    };
    for (const NamedFile& f : inputs) {
        // Two inputs may well be one file; only an output may not meet another file.
        const auto id = f.path.empty() ? std::nullopt : identityOf(f.path);
        if (id) seen.push_back({&f, *id, false});
    }
    for (const NamedFile& f : outputs)
        if (auto e = add(f, true)) return e;
    return std::nullopt;
}

std::string existingFile(const std::string& nameOrPath) {
    std::error_code ec;
    return std::filesystem::is_regular_file(nameOrPath, ec) ? nameOrPath : std::string();
}

}  // namespace vfc
