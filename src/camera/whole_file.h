#pragma once
// Reading a whole input file (a camera path, a viewer script) so that no file makes the reader
// hang or run out of memory: a folder or a device is refused by name, a FIFO that no process
// writes to within `fifoWaitMs` is an error instead of a wait without end, and the text is capped
// in size (/dev/zero, a wrong file of gigabytes). A regular file that changes while it is read is
// refused too: it would be parsed half old, half new. A pipe reached through /dev/stdin or
// /dev/fd/N (`<(vfcview gen-path ...)`) is read to its end, however long its writer takes. Errors
// are one line "FILE: reason".

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace vfc {

// `what` names the kind of file in messages ("camera path", "script").
inline constexpr int kFifoWaitMs = 10'000;
[[nodiscard]] std::optional<std::string> readWholeFile(const std::string& fileName, std::string_view what,
                                                       size_t maxBytes, std::string& text, int fifoWaitMs = kFifoWaitMs);

}  // namespace vfc
