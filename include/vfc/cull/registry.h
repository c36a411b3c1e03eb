#pragma once
// The culler registry: drives --culler, --list-cullers and the viewer's combo box.
// A culler spec is NAME or NAME:OPTIONS, where OPTIONS is a comma list (pc,oct,mask,tr,np),
// "all" or "none".

#include "vfc/cull/culler.h"

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace vfc {

struct CullerInfo {
    std::string_view name;
    std::string_view description;
    uint32_t options;  // VfcOption bits this culler accepts (0: none)
    std::function<std::unique_ptr<Culler>(uint32_t options)> make;
};

[[nodiscard]] const std::vector<CullerInfo>& cullerRegistry();
[[nodiscard]] const CullerInfo* findCuller(std::string_view name);

// Creates the culler for `spec`; on failure returns null and sets `error` (one line, naming the
// culler or option that is wrong).
[[nodiscard]] std::unique_ptr<Culler> createCuller(std::string_view spec, std::string& error);

// One line per culler: name, then description (and its options), for --list-cullers.
[[nodiscard]] std::string describeCullers();

}  // namespace vfc
