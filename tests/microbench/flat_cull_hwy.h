#pragma once
// The flat batch cull (cull/flat_boxes.h) through Google Highway's run-time dispatch, for
// measuring Highway against the project's own dispatch (dispatch_bench.cpp). Not part of vfcview.

#include "cull/flat_boxes.h"

#include <string>

namespace vfc::bench {

// flatCullScalar's result, computed by the best Highway target this CPU runs.
void flatCullHighway(const FlatBoxes& boxes, const WidePlanes& planes, uint64_t* visible);
// That target's name ("AVX2", "AVX3", "SSE4", ...).
[[nodiscard]] std::string highwayTargetName();
// The same through Highway's AVX2 target whatever the CPU's best (the project's own AVX2 kernel's
// instruction set, to compare the two ways at equal width); false where the CPU or the build
// has no AVX2 target.
bool flatCullHighwayAvx2(const FlatBoxes& boxes, const WidePlanes& planes, uint64_t* visible);

}  // namespace vfc::bench
