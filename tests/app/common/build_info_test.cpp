// What --version, the run summaries and the bench reports say the binary was built from: one
// source (app/common/build_info.h), fed by CMake. A fallback here means the configure-time
// definitions no longer reach build_info.cpp.

#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "app/common/build_info.h"

namespace vfc {
namespace {

TEST(BuildInfo, NamesTheConfiguredBuild) {
    const BuildInfo& b = buildInfo();
    EXPECT_TRUE(std::regex_match(std::string(b.version), std::regex("[0-9]+\\.[0-9]+\\.[0-9]+"))) << b.version;
    EXPECT_STRNE(b.version, "0.0.0") << "the project version did not reach build_info.cpp";
    // A checkout's build names its commit (and whether tracked files differed); a tarball says so.
    EXPECT_TRUE(std::regex_match(std::string(b.gitRevision), std::regex("[0-9a-f]{40}(-dirty)?|unknown")))
        << b.gitRevision;
#ifdef VFC_TEST_BUILD_TYPE
    EXPECT_STREQ(b.buildType, VFC_TEST_BUILD_TYPE);
#endif
    EXPECT_STRNE(b.cxxFlags, "unknown") << "the compiler flags did not reach build_info.cpp";
    EXPECT_EQ(&b, &buildInfo());
}

}  // namespace
}  // namespace vfc
