#pragma once
// Checks the binary glTF container (12-byte header, then 8-byte chunk headers and chunk data)
// before tinygltf parses it, so that every truncated or inconsistent file gets a precise reason
// and tinygltf only ever sees a well-formed container.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace vfc {

// True when the bytes start with the GLB magic "glTF" (whatever the file name says).
[[nodiscard]] bool looksLikeGlb(std::span<const uint8_t> bytes);

// The reason the container is unusable, or nothing. Chunk lengths that are not multiples of 4
// are readable and only warned about.
[[nodiscard]] std::optional<std::string> checkGlbContainer(std::span<const uint8_t> bytes,
                                                           std::vector<std::string>& warnings);

}  // namespace vfc
