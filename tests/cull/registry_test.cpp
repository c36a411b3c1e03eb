#include "cull/registry.h"
#include "cull/vfc_options.h"
#include "cull_test_support.h"

#include <gtest/gtest.h>

namespace vfc {
namespace {

TEST(Registry, EveryConfigurationIsCreatableAndNamesItself) {
    const auto specs = test::allCullerSpecs();
    EXPECT_EQ(specs.size(), 8u + 32u + 16u + 16u);
    for (const auto& spec : specs) {
        std::string error;
        auto c = createCuller(spec, error);
        ASSERT_TRUE(c) << spec << ": " << error;
        EXPECT_EQ(c->spec(), spec);
    }
}

TEST(Registry, BadSpecsAreRefusedWithAReason) {
    std::string error;
    EXPECT_FALSE(createCuller("frobnicate", error));
    EXPECT_NE(error.find("unknown culler 'frobnicate'"), std::string::npos);
    EXPECT_FALSE(createCuller("vfc-obb:np", error));  // n/p indices are AABB-only
    EXPECT_NE(error.find("'np'"), std::string::npos);
    EXPECT_FALSE(createCuller("clip-aabb:pc", error));
    EXPECT_FALSE(createCuller("vfc-aabb:pc,,oct", error));
    auto all = createCuller("vfc-aabb:all", error);
    ASSERT_TRUE(all);
    EXPECT_EQ(all->spec(), "vfc-aabb:pc,oct,mask,tr,np");
    EXPECT_EQ(createCuller("vfc-sphere:none", error)->spec(), "vfc-sphere");
}

TEST(Registry, ListingHasOneLinePerCuller) {
    const std::string list = describeCullers();
    size_t lines = 0;
    for (char ch : list) lines += ch == '\n';
    EXPECT_EQ(lines, cullerRegistry().size());
    EXPECT_EQ(list.rfind("none\t", 0), 0u);
}

}  // namespace
}  // namespace vfc
