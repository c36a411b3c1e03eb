#include "app/common/distinct_files.h"

#include <filesystem>
#include <map>
#include <tuple>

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
    std::string path;  // for a file that does not exist yet
    bool operator<(const Identity& o) const { return std::tie(device, inode, path) < std::tie(o.device, o.inode, o.path); }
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
    return Identity{0, 0, resolved.string()};
}

}  // namespace

std::optional<std::string> collidingFiles(std::span<const NamedFile> inputs, std::span<const NamedFile> outputs) {
    struct Seen {
        const NamedFile* file;
        bool output;
    };
    std::map<Identity, Seen> seen;
    // Two inputs may well be one file; only an output may not meet another file.
    for (const NamedFile& f : inputs)
        if (!f.path.empty())
            if (const auto id = identityOf(f.path)) seen.emplace(*id, Seen{&f, false});
    for (const NamedFile& f : outputs) {
        if (f.path.empty()) continue;
        const auto id = identityOf(f.path);
        if (!id) continue;
        const auto [it, added] = seen.emplace(*id, Seen{&f, true});
        if (added) continue;
        const Seen& s = it->second;
        return f.option + " " + f.path +
               (s.output ? " is also where " + s.file->option + " writes" : " is also the " + s.file->option + " it reads");
    }
    return std::nullopt;
}

std::optional<std::string> writesIntoFolder(std::span<const NamedFile> outputs, const NamedFile& folder) {
    struct stat dir {};
    if (folder.path.empty() || ::stat(folder.path.c_str(), &dir) != 0 || !S_ISDIR(dir.st_mode)) return std::nullopt;
    for (const NamedFile& f : outputs) {
        if (f.path.empty()) continue;
        fs::path parent = fs::path(f.path).parent_path();
        if (parent.empty()) parent = ".";
        struct stat st {};
        if (::stat(parent.c_str(), &st) == 0 && st.st_dev == dir.st_dev && st.st_ino == dir.st_ino)
            return f.option + " " + f.path + " is in the " + folder.option + " folder " + folder.path +
                   ", whose files it would replace";
    }
    return std::nullopt;
}

std::optional<std::string> KnownFiles::collision(const std::string& option, const std::string& path) const {
    std::vector<NamedFile> outputs = outputs_;
    outputs.push_back({option, path});
    return collidingFiles(inputs_, outputs);
}

std::string existingFile(const std::string& nameOrPath) {
    std::error_code ec;
    return std::filesystem::is_regular_file(nameOrPath, ec) ? nameOrPath : std::string();
}

}  // namespace vfc
