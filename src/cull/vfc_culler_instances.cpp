// Instantiates the paper's culler for each BV kind: one function per combination of options.
#include "cull/vfc_culler_impl.h"

namespace vfc {

template class VfcCuller<AabbKind>;
template class VfcCuller<ObbKind>;
template class VfcCuller<SphereKind>;

std::unique_ptr<Culler> makeVfcAabbCuller(uint32_t o) { return std::make_unique<VfcCuller<AabbKind>>(o); }
std::unique_ptr<Culler> makeVfcObbCuller(uint32_t o) { return std::make_unique<VfcCuller<ObbKind>>(o); }
std::unique_ptr<Culler> makeVfcSphereCuller(uint32_t o) { return std::make_unique<VfcCuller<SphereKind>>(o); }

}  // namespace vfc
