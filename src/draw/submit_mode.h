#pragma once
// How the visible set reaches GL (docs/drawing.md): one draw call per draw item (`per-leaf`, any
// GL 3.3 context) or a few multi-draw-indirect calls built from the visible set each frame
// (`indirect`, GL 4.3 with vertex-shader storage buffers), or the indirect commands written by a
// compute pass that tests the given leaves against the frustum itself (`gpu`: GPU-driven culling,
// docs/drawing.md). `auto` takes indirect where the context and the scene allow it, else per-leaf;
// it never takes gpu, which is a culler as well as a submission.

#include <optional>
#include <string_view>

namespace vfc {

enum class SubmitMode { Auto, Indirect, PerLeaf, Gpu };

[[nodiscard]] std::optional<SubmitMode> parseSubmitMode(std::string_view name);
[[nodiscard]] std::string_view submitModeName(SubmitMode mode);
// "auto|indirect|per-leaf|gpu", for usage lines and error messages.
[[nodiscard]] std::string_view submitModeChoices();

}  // namespace vfc
