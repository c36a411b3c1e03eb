#pragma once
// Catches a command line whose result file is one of its inputs or another of its results
// (`--camera-path p.csv --timings p.csv` would replace the path with the timings; `--timings x
// --summary x` keeps only the last). Paths are compared after resolving `.`, `..` and symbolic
// links; what is written in place (a device, a FIFO: /dev/null for two results) is not a file
// that could be lost, and is never a collision.

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace vfc {

struct NamedFile {
    std::string option;  // as the command line names it: "--timings", "SCENE"
    std::string path;    // empty: not given
};

// The first collision, as one line ("--timings p.csv is also the --camera-path it reads");
// nothing when every result is a file of its own. Files that exist are the same when they are
// one file (device and inode: hard links, `./x` and `x`); new ones when their resolved paths are.
[[nodiscard]] std::optional<std::string> collidingFiles(std::span<const NamedFile> inputs,
                                                        std::span<const NamedFile> outputs);

// Whether one of `outputs` would land in `folder` (a folder the run reads, such as the reference
// frames): one line naming it, or nothing (also when the folder does not exist).
[[nodiscard]] std::optional<std::string> writesIntoFolder(std::span<const NamedFile> outputs, const NamedFile& folder);

// The files a long run (the viewer) reads and keeps writing, against which each file a command
// writes later is checked: a screenshot or a saved path must not replace the script, the scene,
// a played path or the timings.
class KnownFiles {
public:
    void addInput(std::string option, std::string path) { inputs_.push_back({std::move(option), std::move(path)}); }
    void addOutput(std::string option, std::string path) { outputs_.push_back({std::move(option), std::move(path)}); }
    // Whether `path`, written for `option` ("screenshot"), would replace one of them.
    [[nodiscard]] std::optional<std::string> collision(const std::string& option, const std::string& path) const;

private:
    std::vector<NamedFile> inputs_, outputs_;
};

// `nameOrPath` when it is a file that exists, else empty: a scene argument may be a built-in
// name, which is no file an output could meet.
[[nodiscard]] std::string existingFile(const std::string& nameOrPath);

}  // namespace vfc
