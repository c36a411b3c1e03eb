#pragma once
// Catches a command line whose result file is one of its inputs or another of its results
// (`--camera-path p.csv --timings p.csv` would replace the path with the timings; `--timings x
// --summary x` keeps only the last). Paths are compared after resolving `.`, `..` and symbolic
// links; what is written in place (a device, a FIFO: /dev/null for two results) is not a file
// that could be lost, and is never a collision.

#include <optional>
#include <span>
#include <string>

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

// `nameOrPath` when it is a file that exists, else empty: a scene argument may be a built-in
// name, which is no file an output could meet.
[[nodiscard]] std::string existingFile(const std::string& nameOrPath);

}  // namespace vfc
