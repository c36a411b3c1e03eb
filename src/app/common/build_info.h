#pragma once
// What this binary was built from, for --version and the run summaries and bench reports. Fixed at
// configure time: a rebuild after a commit without reconfiguring keeps the old revision (a summary
// records the build, not the checkout). Only build_info.cpp sees the compile definitions, so a new
// revision recompiles one file.

namespace vfc {

struct BuildInfo {
    const char* version;      // the project's version (CMake's PROJECT_VERSION)
    const char* gitRevision;  // `git rev-parse HEAD` when configured, or "unknown"
    const char* buildType;    // CMAKE_BUILD_TYPE, or "unknown"
    const char* cxxFlags;     // the C++ flags of that build type, or "unknown"
};

[[nodiscard]] const BuildInfo& buildInfo();

}  // namespace vfc
