#include "app/common/build_info.h"

#include "git_revision.h"  // generated at build time (write_git_revision.cmake)

#ifndef VFC_VERSION
#define VFC_VERSION "0.0.0"
#endif
#ifndef VFC_BUILD_TYPE
#define VFC_BUILD_TYPE "unknown"
#endif
#ifndef VFC_CXX_FLAGS
#define VFC_CXX_FLAGS "unknown"
#endif

namespace vfc {

const BuildInfo& buildInfo() {
    static constexpr BuildInfo kInfo{VFC_VERSION, VFC_GIT_REVISION, VFC_BUILD_TYPE, VFC_CXX_FLAGS};
    return kInfo;
}

}  // namespace vfc
