#pragma once
// Entry points of the wide traversal per kernel and width: one call per view, dispatched once
// per cull (never per node). The AVX2 ones are compiled for AVX2 alone (wide_kernels_avx2.cpp)
// and must be called only when detectedSimdLevel() says the CPU has it.

#include "cull/wide_traversal.h"

namespace vfc {

template <int W>
using WideCullFn = void (*)(const WideTree<W>&, WideStackEntry*, const WidePlanes&, VisibleSet&, CullStats*,
                            uint8_t*);

template <int W>
struct WideCullFns {
    WideCullFn<W> fast, counting;
};

template <int W>
WideCullFns<W> wideCullScalar();
template <int W>
WideCullFns<W> wideCullSse2();
WideCullFns<8> wideCullAvx2();

}  // namespace vfc
