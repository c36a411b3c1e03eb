#pragma once
// What this binary was built from, for --version and the run summaries and bench reports. The
// version, build type and flags are fixed at configure time; the git revision is refreshed at
// every build (src/app/common/write_git_revision.cmake). Only build_info.cpp sees them, so a new
// revision recompiles one file.

namespace vfc {

struct BuildInfo {
    const char* version;      // the project's version (CMake's PROJECT_VERSION)
    const char* gitRevision;  // `git rev-parse HEAD` when built, "-dirty" after it when tracked
                              // files differed from it, or "unknown" outside a git checkout
    const char* buildType;    // CMAKE_BUILD_TYPE, or "unknown"
    const char* cxxFlags;     // the C++ flags of that build type, or "unknown"
};

[[nodiscard]] const BuildInfo& buildInfo();

}  // namespace vfc
