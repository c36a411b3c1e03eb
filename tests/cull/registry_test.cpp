#include "vfc/cull/registry.h"
#include "vfc/cull/vfc_options.h"
#include "cull_test_support.h"

#include <gtest/gtest.h>

#include <iterator>
#include <set>

namespace vfc {
namespace {

TEST(Registry, EveryConfigurationIsCreatableAndNamesItself) {
    const auto specs = allCullerConfigs();
    // The other cullers, vfc-aabb's 32 paper combinations and vfc-obb's, -sphere's, -dop14's and
    // -dop18's 16 each, and for each of those five section 5's four variants, alone and with all.
    EXPECT_EQ(specs.size(), 13u + 32u + 4 * 16u + 5 * 4 * 2u);
    for (const auto& spec : specs) {
        std::string error;
        auto c = createCuller(spec, error);
        ASSERT_TRUE(c) << spec << ": " << error;
        EXPECT_EQ(c->spec(), spec);
    }
}

TEST(Registry, EveryEntryKnowsItsVolumeKindAndFamily) {
    struct Expected {
        std::string_view name;
        VolumeKind volume;
        bool paperFamily;
    };
    constexpr Expected kExpected[] = {
        {"none", VolumeKind::None, false},           {"clip-aabb", VolumeKind::Aabb, false},
        {"exact-sphere", VolumeKind::Sphere, false}, {"plane-sphere", VolumeKind::Sphere, false},
        {"vfc-aabb", VolumeKind::Aabb, true},        {"vfc-obb", VolumeKind::Obb, true},
        {"vfc-sphere", VolumeKind::Sphere, true},    {"simd-aabb", VolumeKind::Aabb, false},
        {"wide4-aabb", VolumeKind::Aabb, false},      {"wide8-aabb", VolumeKind::Aabb, false},
        {"flat-aabb", VolumeKind::Aabb, false},       {"frontier-aabb", VolumeKind::Aabb, false},
        {"simd-aabb-mt", VolumeKind::Aabb, false},
        {"simple-sphere", VolumeKind::Sphere, false}, {"simple-sphere-octant", VolumeKind::Sphere, false},
        {"simple-sphere-nonsym", VolumeKind::Sphere, false},
        {"vfc-dop14", VolumeKind::Dop14, true},       {"vfc-dop18", VolumeKind::Dop18, true},
    };
    // A new culler must be added here, with the volume it reads.
    ASSERT_EQ(cullerRegistry().size(), std::size(kExpected));
    for (const Expected& e : kExpected) {
        const CullerInfo* c = findCuller(e.name);
        ASSERT_TRUE(c) << e.name;
        EXPECT_EQ(c->volume, e.volume) << e.name;
        EXPECT_EQ(c->paperFamily, e.paperFamily) << e.name;
        // Only the paper's family has switchable optimizations.
        EXPECT_EQ(c->options != 0, e.paperFamily) << e.name;
    }
}

TEST(Registry, OnePaperCullerPerVolumeKind) {
    EXPECT_EQ(findPaperCuller(VolumeKind::Aabb)->name, "vfc-aabb");
    EXPECT_EQ(findPaperCuller(VolumeKind::Obb)->name, "vfc-obb");
    EXPECT_EQ(findPaperCuller(VolumeKind::Sphere)->name, "vfc-sphere");
    EXPECT_EQ(findPaperCuller(VolumeKind::Dop14)->name, "vfc-dop14");
    EXPECT_EQ(findPaperCuller(VolumeKind::Dop18)->name, "vfc-dop18");
    EXPECT_EQ(findPaperCuller(VolumeKind::None), nullptr);
    for (VolumeKind k : {VolumeKind::None, VolumeKind::Aabb, VolumeKind::Obb, VolumeKind::Sphere, VolumeKind::Dop14,
                         VolumeKind::Dop18})
        EXPECT_EQ(parseVolumeKind(volumeKindName(k)), k);
    EXPECT_FALSE(parseVolumeKind("box"));
}

// Every name with every subset of every option (accepted or not) is tried: exactly the subsets of
// the culler's options are accepted. The configuration list holds, each once, every accepted
// combination of the paper's options, and each of section 5's variants alone and with all of them.
TEST(Registry, ConfigurationsAreExactlyTheAcceptedSpecs) {
    const std::vector<std::string> configs = allCullerConfigs();
    const std::set<std::string> listed(configs.begin(), configs.end());
    EXPECT_EQ(listed.size(), configs.size()) << "duplicates";
    std::set<std::string> expected;
    for (const CullerInfo& info : cullerRegistry()) {
        for (uint32_t bits = 0; bits <= kAllVfcOptions; ++bits) {
            std::string error;
            auto c = createCuller(formatCullerSpec(info.name, bits), error);
            EXPECT_EQ(c != nullptr, (bits & ~info.options) == 0) << info.name << " " << bits << ": " << error;
            if (!c) continue;
            const uint32_t future = bits & kFutureVfcOptions, paper = bits & kPaperVfcOptions;
            const bool single = future != 0 && (future & (future - 1)) == 0;
            if (future == 0 || (single && (paper == 0 || paper == (info.options & kPaperVfcOptions))))
                expected.insert(c->spec());
        }
    }
    EXPECT_EQ(expected, listed);
    EXPECT_EQ(configs.front(), "none");
    EXPECT_EQ(cullerNameOf("vfc-aabb:pc,oct"), "vfc-aabb");
    EXPECT_EQ(cullerNameOf("simd-aabb"), "simd-aabb");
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
    EXPECT_EQ(all->spec(), "vfc-aabb:pc,oct,mask,tr,np,nf,ic,io,cone");
    EXPECT_EQ(createCuller("vfc-sphere:none", error)->spec(), "vfc-sphere");
}

TEST(Registry, ListingHasOneLinePerCuller) {
    const std::string list = describeCullers();
    size_t lines = 0;
    for (char ch : list) lines += ch == '\n';
    EXPECT_EQ(lines, cullerRegistry().size());
    EXPECT_EQ(list.rfind("none\t", 0), 0u);
}

// A hierarchy without nodes (an empty glTF scene): every culler binds it and culls nothing,
// frame after frame, also when the camera keeps still or translates (the temporal cullers' paths).
TEST(Registry, EveryCullerCullsAnEmptyHierarchyToNothing) {
    const CullHierarchy empty;
    CameraPose pose;
    const Projection proj = Projection::perspective(1.0, 1.5, 0.1, 100.0);
    for (const std::string& spec : allCullerConfigs()) {
        auto c = test::mustCreate(spec);
        c->bind(empty);
        std::vector<uint8_t> verdicts;
        c->recordVerdicts(&verdicts);
        VisibleSet visible;
        for (int frame = 0; frame < 4; ++frame) {
            if (frame == 3) pose.position.x += 1.0;
            Frustum f;
            ASSERT_FALSE(makeFrustum(pose, proj, 1.0f, f));
            CullStats stats;
            c->cull(f, visible, frame % 2 ? nullptr : &stats);
            EXPECT_TRUE(visible.ranges().empty()) << spec << " frame " << frame;
            EXPECT_EQ(stats.visibleLeaves, 0u) << spec;
        }
    }
}

}  // namespace
}  // namespace vfc
