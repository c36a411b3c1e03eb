#pragma once
// "--resolution WxH", shared by the viewer, the headless capture and the bench (which needs only
// the aspect, to cull exactly the frusta a capture of that size renders).

#include <string_view>

namespace vfc {

// "WxH" with 1 <= W, H <= 16384.
[[nodiscard]] bool parseResolution(std::string_view text, int& width, int& height);

}  // namespace vfc
