// Instantiates the paper's culler for one volume kind (SphereKind): one function per combination of
// the options that change the node test, 2^8 or 2^9 of them. One translation unit per kind, so
// that they compile in parallel.
#include "cull/vfc_culler_impl.h"

namespace vfc {

template class VfcCuller<SphereKind>;

std::unique_ptr<Culler> makeVfcSphereCuller(uint32_t o) { return std::make_unique<VfcCuller<SphereKind>>(o); }

}  // namespace vfc
