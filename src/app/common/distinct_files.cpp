#include "app/common/distinct_files.h"

#include <filesystem>
#include <vector>

#include <sys/stat.h>

namespace vfc {
namespace {
namespace fs = std::filesystem;

// The path as the file system will resolve it, or nothing for what is written in place or
// cannot be a file (a device, a FIFO, a folder).
std::optional<fs::path> fileIdentity(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) return std::nullopt;
    std::error_code ec;
    fs::path resolved = fs::weakly_canonical(fs::absolute(path, ec), ec);
    if (ec) return std::nullopt;
    return resolved;
}

}  // namespace

std::optional<std::string> collidingFiles(std::span<const NamedFile> inputs, std::span<const NamedFile> outputs) {
    struct Seen {
        const NamedFile* file;
        fs::path identity;
        bool output;
    };
    std::vector<Seen> seen;
    const auto add = [&seen](const NamedFile& f, bool output) -> std::optional<std::string> {
        if (f.path.empty()) return std::nullopt;
        const auto id = fileIdentity(f.path);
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
        const auto id = f.path.empty() ? std::nullopt : fileIdentity(f.path);
        if (id) seen.push_back({&f, *id, false});
    }
    for (const NamedFile& f : outputs)
        if (auto e = add(f, true)) return e;
    return std::nullopt;
}

}  // namespace vfc
