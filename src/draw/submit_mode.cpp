#include "draw/submit_mode.h"

namespace vfc {

std::optional<SubmitMode> parseSubmitMode(std::string_view name) {
    if (name == "auto") return SubmitMode::Auto;
    if (name == "indirect") return SubmitMode::Indirect;
    if (name == "per-leaf") return SubmitMode::PerLeaf;
    if (name == "gpu") return SubmitMode::Gpu;
    return std::nullopt;
}

std::string_view submitModeName(SubmitMode mode) {
    switch (mode) {
        case SubmitMode::Auto: return "auto";
        case SubmitMode::Indirect: return "indirect";
        case SubmitMode::PerLeaf: return "per-leaf";
        case SubmitMode::Gpu: return "gpu";
    }
    return "auto";
}

std::string_view submitModeChoices() { return "auto|indirect|per-leaf|gpu"; }

}  // namespace vfc
