#pragma once
// What the current context offers the batched submissions (indirect, gpu), for draw/submit_support.h's rule.

#include "draw/submit_support.h"

namespace vfc {

[[nodiscard]] IndirectSupport currentIndirectSupport();

}  // namespace vfc
