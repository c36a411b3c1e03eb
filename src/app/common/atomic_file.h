#pragma once
// Writing result files so that none is ever left half-written looking complete: the bytes go to
// a temporary file in the same folder, which is renamed over the target only once complete (over
// a symbolic link's target, for a link to a plain file, so the link stays). What a rename would
// replace is written into instead: this process's stdout or stderr however named (/dev/stdout),
// at its offset and never truncated; a device such as /dev/null; a FIFO, once a process opens it
// to read (within 10 s, else an error); a link to nothing yet. A folder or a block device is
// refused. A reader that closes part-way is an error line (SIGPIPE is ignored: main.cpp).

#include <optional>
#include <string>
#include <string_view>

namespace vfc {

// Writes `bytes` to `path` atomically. Returns a one-line error naming the file on failure (and
// leaves no temporary behind).
[[nodiscard]] std::optional<std::string> writeFileAtomically(const std::string& path, std::string_view bytes);

// Whether `path` is written into rather than replaced: this process's stdout or stderr however
// named, a character device or a FIFO (a pipe's reader). Its name says nothing of the format, so
// a command that checks an output's extension does not check such a one.
[[nodiscard]] bool writtenInPlace(const std::string& path);

// Creates the folder that will hold `path` (with its parents) and checks that a file can be
// created there, so that a run fails before its first frame rather than after its last.
[[nodiscard]] std::optional<std::string> prepareOutputFolder(const std::string& path);

// Whether `path` could be written, judged without creating anything: its folder takes files, or
// the nearest folder above it that exists lets the missing ones be made. For commands that work
// a while before they write (a load, a benchmark): they fail first, and a failed run leaves no
// empty folder behind. The write itself still goes through prepareOutputFolder.
[[nodiscard]] std::optional<std::string> checkOutputFolder(const std::string& path);

}  // namespace vfc
