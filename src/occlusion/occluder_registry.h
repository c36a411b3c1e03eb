#pragma once
// The list of occlusion stages behind --occlusion, --list-occluders, the viewer's Culling panel and
// the bench: name, description, accepted options, factory. A spec is NAME or NAME:OPTION.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "occlusion/occluder.h"

namespace vfc {

struct OccluderInfo {
    std::string name;
    std::string description;
    std::vector<std::string> options;  // one of them may follow the name, e.g. "hiz:gpu"
};

[[nodiscard]] const std::vector<OccluderInfo>& occluderInfos();
// Null with a one-line `error` for an unknown name or option.
[[nodiscard]] std::unique_ptr<Occluder> createOccluder(std::string_view spec, std::string& error);
// The reason `spec` cannot be made, or nullopt: for command-line checks before any GL exists.
[[nodiscard]] std::optional<std::string> occluderSpecError(std::string_view spec);
// Every spec: each name, and each name with each of its options.
[[nodiscard]] std::vector<std::string> allOccluderSpecs();
// The --list-occluders text.
[[nodiscard]] std::string occluderListText();

}  // namespace vfc
