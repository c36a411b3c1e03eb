#pragma once
// `--max-memory SIZE`, taken by every mode and subcommand: the process's data size is limited
// (RLIMIT_DATA: heap and private mappings) so that an import or scene that would exceed it stops
// with "out of memory" and exit 2 instead of driving the machine into swap. No limit by default.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vfc {

// "512M", "4G", "1.5G", "1048576": bytes, with an optional K, M, G or T (powers of 1024). At least
// 16 MiB (below that nothing starts).
[[nodiscard]] std::optional<uint64_t> parseByteSize(std::string_view text);

// Removes every `--max-memory SIZE` / `--max-memory=SIZE` before `--` from `args` and applies
// the last one. Returns the usage error, if any (a missing or bad size, or a limit the system
// refuses). Any argument spelled so is taken, even where it would be another option's value
// (`-o --max-memory`): name such a file `./--max-memory`.
[[nodiscard]] std::optional<std::string> takeMemoryLimit(std::vector<std::string_view>& args);

// The limit applied, or 0 when there is none.
[[nodiscard]] uint64_t memoryLimit();

}  // namespace vfc
