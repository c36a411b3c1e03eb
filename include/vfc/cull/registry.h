#pragma once
// The culler registry: drives --culler, --list-cullers, --list-culler-configs and the viewer's
// culler choice.
// A culler spec is NAME or NAME:OPTIONS, where OPTIONS is a comma list (pc,oct,mask,tr,np),
// "all" or "none".

#include "vfc/cull/culler.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vfc {

// The hierarchy's bounding volume a culler tests (None: it tests nothing).
enum class VolumeKind : uint8_t { None, Aabb, Obb, Sphere, Dop14, Dop18 };
// "none", "aabb", "obb", "sphere", "dop14", "dop18"
[[nodiscard]] std::string_view volumeKindName(VolumeKind kind);
[[nodiscard]] std::optional<VolumeKind> parseVolumeKind(std::string_view name);

struct CullerInfo {
    std::string_view name;
    std::string_view description;
    VolumeKind volume;
    // One of the paper's switchable cullers (vfc-*): one entry per volume kind, all with the same
    // optimizations, so a viewer may switch the kind and keep the options.
    bool paperFamily;
    uint32_t options;  // VfcOption bits this culler accepts (0: none)
    std::function<std::unique_ptr<Culler>(uint32_t options)> make;
};

[[nodiscard]] const std::vector<CullerInfo>& cullerRegistry();
[[nodiscard]] const CullerInfo* findCuller(std::string_view name);
// The paper's culler that tests `kind`, or null.
[[nodiscard]] const CullerInfo* findPaperCuller(VolumeKind kind);
// The registry name of a spec: NAME or NAME:OPTIONS.
[[nodiscard]] std::string_view cullerNameOf(std::string_view spec);

// The configurations the tests sweep, in registry order: each culler, and for one with options every
// combination of the paper's options (in increasing option bits), then each of section 5's
// variants alone and with all the paper's options; each spelled as its culler's spec() spells it.
// (Any other combination is valid too: createCuller takes it.)
[[nodiscard]] std::vector<std::string> allCullerConfigs();

// Creates the culler for `spec`; on failure returns null and sets `error` (one line, naming the
// culler or option that is wrong).
[[nodiscard]] std::unique_ptr<Culler> createCuller(std::string_view spec, std::string& error);

// One line per culler: name, then description (and its options), for --list-cullers.
[[nodiscard]] std::string describeCullers();

}  // namespace vfc
