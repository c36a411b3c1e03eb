// Every command's options, parsed without running the command: names, defaults, checks and the
// rules that are the command's own (repeatable --culler, --quick as a default, ...).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "app/bench/bench_options.h"
#include "app/export/export_command.h"
#include "app/gen_path/gen_path_options.h"
#include "app/headless/headless_options.h"
#include "app/viewer/viewer_options.h"

namespace vfc {
namespace {

using Args = std::vector<std::string_view>;

std::optional<HeadlessOptions> headless(Args args, std::string& error) {
    return parseHeadlessOptions(args, error);
}
std::optional<ViewerOptions> viewer(Args args, std::string& error) {
    return parseViewerOptions(args, error);
}

TEST(HeadlessOptions, DefaultsAndValues) {
    std::string error;
    const auto d = headless({"--headless"}, error);
    ASSERT_TRUE(d) << error;
    EXPECT_EQ(d->cullers, std::vector<std::string>{"none"});
    EXPECT_EQ(d->warmup, 2);
    EXPECT_FALSE(d->frames);
    EXPECT_EQ(d->depthSeed, DepthSeedMode::Auto);
    const auto o = headless({"cell",
                             "--headless",
                             "--backend=osmesa",
                             "--frames",
                             "3",
                             "--warmup=0",
                             "--resolution",
                             "64x36",
                             "--hierarchy=rebuilt",
                             "--reference",
                             "ref",
                             "--output",
                             "f.png",
                             "--reference-threshold",
                             "0.5",
                             "--reference-tolerance=9",
                             "--frame-timeout",
                             "1.5",
                             "--hud",
                             "--no-depth-seed",
                             "--quiet"},
                            error);
    ASSERT_TRUE(o) << error;
    EXPECT_EQ(o->scene, "cell");
    EXPECT_EQ(o->backend, HeadlessBackend::OsMesa);
    EXPECT_EQ(o->frames, 3);
    EXPECT_EQ(o->warmup, 0);
    EXPECT_EQ(o->width, 64);
    EXPECT_EQ(o->height, 36);
    EXPECT_EQ(o->hierarchy, HierarchyKind::Rebuilt);
    EXPECT_EQ(o->referenceThreshold, 0.5);
    EXPECT_EQ(o->referenceTolerance, 9);
    EXPECT_EQ(o->frameTimeoutSeconds, 1.5);
    EXPECT_TRUE(o->hud && o->quiet);
    EXPECT_EQ(o->depthSeed, DepthSeedMode::Off);
    EXPECT_EQ(headless({"--headless", "--depth-seed"}, error)->depthSeed, DepthSeedMode::On);
}

TEST(HeadlessOptions, CullerRepeatsAndReplacesTheDefault) {
    std::string error;
    const auto o = headless({"--headless", "--culler", "none", "--culler=vfc-aabb:pc"}, error);
    ASSERT_TRUE(o) << error;
    EXPECT_EQ(o->cullers, (std::vector<std::string>{"none", "vfc-aabb:pc"}));
}

TEST(HeadlessOptions, BadInputIsOneLine) {
    const std::pair<Args, std::string> cases[] = {
        {{"--headless", "--bogus"}, "unknown option '--bogus'"},
        {{"--headless", "--frames"}, "--frames needs a value"},
        {{"--headless", "--frames", "0"}, "--frames must be a whole number >= 1, not '0'"},
        {{"--headless", "--backend", "vulkan"},
         "--backend must be auto, osmesa or egl, not 'vulkan'"},
        {{"--headless", "--culler", "nope"}, "unknown culler 'nope' (see --list-cullers)"},
        {{"--headless", "--reference-threshold", "2"},
         "--reference-threshold must be a fraction in [0, 1], not '2'"},
        {{"--headless", "--frame-timeout", "0"},
         "--frame-timeout must be a positive number of seconds, at most 1e6, not '0'"},
        {{"--headless", "--frame-timeout", "1e7"},
         "--frame-timeout must be a positive number of seconds, at most 1e6, not '1e7'"},
        {{"--headless", "--reference", "dir"},
         "--reference needs --output (the frames to compare)"},
        {{"a", "b", "--headless"}, "unexpected argument 'b'"},
        {{"--headless", "--frames", "2147483648"},
         "--frames must be a whole number from 1 to 2147483647, not '2147483648'"},
        // Half-honoured requests: refused, not settled silently.
        {{"--headless", "--output", "a.png", "--output=b.png"}, "--output is given twice; it takes one value"},
        {{"--headless", "--depth-seed", "--no-depth-seed"}, "--depth-seed and --no-depth-seed are given together"},
        {{"--headless", "--culler", "none", "--culler=none"}, "--culler none is given twice"},
        {{"--headless", "--occlusion", "hiz", "--occlusion", "hiz"}, "--occlusion hiz is given twice"},
        {{"--headless", "--output", "f.jpg"}, "--output f.jpg: frames are written as PNG; the name must end in .png"},
        {{"--headless", "--reference-tolerance", "3"},
         "--reference-threshold and --reference-tolerance need --reference (the frames to compare with)"},
        {{"--headless", "--screenshot", "s.png"},
         "--screenshot is the viewer's (the capture has no window; leave out --headless)"},
        {{"--headless", "--hidden"}, "--hidden is the viewer's (the capture has no window; leave out --headless)"},
        {{"--headless", "--culler", "vfc-aabb:"},
         "culler 'vfc-aabb': nothing after ':' (give options, or leave out the ':')"},
        {{"--headless", "--culler", "vfc-aabb:pc,all"}, "culler 'vfc-aabb': 'all' stands alone, not in a list"},
        {{"--headless", "--culler", "vfc-aabb:pc,,mask"}, "culler 'vfc-aabb': an empty option in the list"},
    };
    for (const auto& [args, expected] : cases) {
        std::string error;
        EXPECT_FALSE(headless(args, error));
        EXPECT_EQ(error, expected);
    }
}

TEST(HeadlessOptions, SceneAfterDoubleDash) {
    std::string error;
    const auto o = headless({"--headless", "--", "-x.glb"}, error);
    ASSERT_TRUE(o) << error;
    EXPECT_EQ(o->scene, "-x.glb");
}

TEST(ViewerOptions, DefaultsValuesAndChecks) {
    std::string error;
    const auto d = viewer({}, error);
    ASSERT_TRUE(d) << error;
    EXPECT_EQ(d->culler, kDefaultViewerCuller);
    EXPECT_TRUE(d->vsync);
    EXPECT_EQ(d->depthSeed, DepthSeedMode::Auto);
    const auto o =
        viewer({"--culler", "clip-aabb", "--frames=4", "--screenshot", "s.png",
                "--camera-path", "p.csv", "--step-path", "--no-vsync", "--no-depth-seed", "--hidden", "--", "-x.glb"},
               error);
    ASSERT_TRUE(o) << error;
    EXPECT_EQ(o->culler, "clip-aabb");
    EXPECT_EQ(o->frames, 4);
    EXPECT_EQ(o->scene, "-x.glb");
    EXPECT_TRUE(o->stepPath && o->hidden && !o->vsync);
    EXPECT_EQ(o->depthSeed, DepthSeedMode::Off);
    EXPECT_EQ(viewer({"--depth-seed"}, error)->depthSeed, DepthSeedMode::On);
    EXPECT_FALSE(viewer({"--screenshot", "s.png"}, error));
    EXPECT_EQ(error, "--screenshot needs --frames N (the frame to capture)");
    EXPECT_FALSE(viewer({"--step-path"}, error));
    EXPECT_EQ(error, "--step-path needs --camera-path FILE");
    EXPECT_FALSE(viewer({"--bogus", "factory"}, error));
    EXPECT_EQ(error, "unknown option '--bogus'");
    EXPECT_FALSE(viewer({"factory", "--script"}, error));
    EXPECT_EQ(error, "--script needs a value");
    EXPECT_FALSE(viewer({"--culler=none", "--culler", "clip-aabb"}, error));
    EXPECT_EQ(error, "--culler is given twice; it takes one value") << "the viewer starts with one culler";
    EXPECT_FALSE(viewer({"--frames", "1", "--screenshot", "s.jpg"}, error));
    EXPECT_EQ(error, "--screenshot s.jpg: it is written as PNG; the name must end in .png");
    EXPECT_FALSE(viewer({"--output", "f.png"}, error));
    EXPECT_EQ(error, "--output is the headless capture's (add --headless)");
    EXPECT_FALSE(viewer({"--quiet"}, error));
    EXPECT_EQ(error, "--quiet is the headless capture's (add --headless)");
}

TEST(ViewerOptions, OcclusionStageIsCheckedBeforeAnyWindow) {
    std::string error;
    EXPECT_EQ(viewer({}, error)->occlusion, "none");
    const auto o = viewer({"--occlusion", "hiz:cpu"}, error);
    ASSERT_TRUE(o) << error;
    EXPECT_EQ(o->occlusion, "hiz:cpu");
    EXPECT_FALSE(viewer({"--occlusion", "nope"}, error));
    EXPECT_EQ(error, "unknown occluder 'nope' (see --list-occluders)");
    EXPECT_FALSE(viewer({"--occlusion=hiz:fast"}, error));
    EXPECT_EQ(error, "occluder 'hiz': unknown option 'fast' (one of: cpu gpu)");
}

std::optional<std::string> bench(Args args, BenchOptions& o) {
    return parseBenchOptions(args, o);
}

TEST(BenchOptions, QuickSetsOnlyTheDefaults) {
    BenchOptions quick, framesFirst, framesLast;
    EXPECT_FALSE(bench({"--quick"}, quick));
    EXPECT_EQ(quick.frames, 60);
    EXPECT_EQ(quick.repeats, 3);
    EXPECT_FALSE(bench({"--frames", "50", "--repeats=5", "--quick"}, framesFirst));
    EXPECT_FALSE(bench({"--quick", "--frames=50", "--repeats", "5"}, framesLast));
    for (const BenchOptions* o : {&framesFirst, &framesLast}) {
        EXPECT_EQ(o->frames, 50);
        EXPECT_EQ(o->repeats, 5);
        EXPECT_TRUE(o->framesGiven && o->quick);
    }
}

TEST(BenchOptions, ValuesAndChecks) {
    BenchOptions o;
    EXPECT_FALSE(
        bench({"--scenes=cell,city", "--nav", "rotation", "--seed", "7", "--camera-path", "p.csv", "--hierarchy",
               "authored", "--resolution=640x480", "--output", "out/x", "--frame-counters"},
              o));
    EXPECT_EQ(o.scenes, (std::vector<std::string>{"cell", "city"}));
    EXPECT_EQ(o.navigation, std::vector<std::string>{"rotation"});
    EXPECT_EQ(o.seed, 7u);
    EXPECT_EQ(o.hierarchy, HierarchyKind::Authored);
    EXPECT_EQ(o.width, 640);
    EXPECT_TRUE(o.frameCounters);
    BenchOptions b;
    EXPECT_EQ(bench({"--frames", "1"}, b).value_or(""),
              "--frames must be a whole number >= 2, not '1'");
    EXPECT_EQ(bench({"--nav", "fly"}, b).value_or(""),
              "--nav must be a list of general, random, rotation, translation, not 'fly'");
    EXPECT_EQ(bench({"--scenes", ""}, b).value_or(""),
              "--scenes must be a list of scenes, none of them empty, not ''");
    EXPECT_EQ(bench({"--scenes="}, b).value_or(""), "--scenes must be a list of scenes, none of them empty, not ''")
        << "--scenes= is the empty value, not the next argument's";
    EXPECT_EQ(bench({"--scenes", "cell,"}, b).value_or(""),
              "--scenes must be a list of scenes, none of them empty, not 'cell,'");
    EXPECT_EQ(bench({"--nav="}, b).value_or(""),
              "--nav must be a list of general, random, rotation, translation, not ''");
    EXPECT_EQ(bench({"--output="}, b).value_or(""), "--output needs a value, not an empty one");
    EXPECT_EQ(bench({"--quick", "--bogus"}, b).value_or(""), "unknown option '--bogus'");
    EXPECT_EQ(bench({"--no-depth-seed"}, b).value_or(""),
              "--occlusion, --submit, --spread, --paths and --[no-]depth-seed need --frames-rendered");
    BenchOptions fresh;
    EXPECT_EQ(bench({"--paths", "p"}, fresh).value_or(""),
              "--occlusion, --submit, --spread, --paths and --[no-]depth-seed need --frames-rendered");
    BenchOptions generated;
    EXPECT_EQ(bench({"--resolution", "64x64"}, generated).value_or(""),
              "--hierarchy and --resolution need --camera-path (or --frames-rendered)");
    BenchOptions rendered;
    EXPECT_EQ(rendered.depthSeed, DepthSeedMode::Auto);
    EXPECT_FALSE(bench({"--frames-rendered", "--no-depth-seed"}, rendered));
    EXPECT_EQ(rendered.depthSeed, DepthSeedMode::Off);
    EXPECT_FALSE(bench({"--frames-rendered", "--depth-seed"}, rendered));
    EXPECT_EQ(rendered.depthSeed, DepthSeedMode::On);
    BenchOptions seeded, counted;
    EXPECT_EQ(bench({"--frames-rendered", "--seed", "3"}, seeded).value_or(""),
              "--frames-rendered renders the committed paths and writes every frame's counters to frames.csv: "
              "--seed and --frame-counters do not apply");
    EXPECT_TRUE(bench({"--frames-rendered", "--frame-counters"}, counted));
    BenchOptions both;
    EXPECT_EQ(bench({"--frames-rendered", "--depth-seed", "--no-depth-seed"}, both).value_or(""),
              "--depth-seed and --no-depth-seed are given together");
    BenchOptions help;
    EXPECT_FALSE(bench({"--frames", "7", "-h"}, help));
    EXPECT_TRUE(help.help);
}

TEST(GenPathOptions, ValuesAndChecks) {
    GenPathOptions o;
    const Args good{"rotation", "--bounds=-10,0,-5,30,4,5", "--frames", "90", "--seed=4", "-o",
                    "p.csv"};
    const cli::ParseResult r = parseGenPathOptions(good, o);
    EXPECT_FALSE(r.error) << *r.error;
    EXPECT_EQ(o.kind, NavigationKind::Rotation);
    ASSERT_TRUE(o.bounds);
    EXPECT_EQ((*o.bounds)[0], -10);
    EXPECT_EQ((*o.bounds)[5], 5);
    EXPECT_EQ(o.frames, 90);
    EXPECT_EQ(o.seed, 4u);
    EXPECT_EQ(o.output, "p.csv");
    const std::pair<Args, std::string> bad[] = {
        {{"bogus", "-o", "p.csv"},
         "unknown KIND 'bogus' (one of general, random, rotation, translation)"},
        {{"general"}, "missing -o FILE.csv (or FILE.path)"},
        {{"-o", "p.csv"}, "missing KIND (one of general, random, rotation, translation)"},
        {{"general", "--frames", "1", "-o", "p.csv"},
         "--frames must be a whole number from 2 to 2000000, not '1'"},
        {{"general", "--seed", "-1", "-o", "p.csv"},
         "--seed must be a whole number >= 0, not '-1'"},
        {{"general", "--bounds", "0,0,0,1,1", "-o", "p.csv"},
         "--bounds must be six finite numbers X0,Y0,Z0,X1,Y1,Z1, not '0,0,0,1,1'"},
        {{"general", "--bounds", "0,0,0,1,1,1,", "-o", "p.csv"},
         "--bounds must be six finite numbers X0,Y0,Z0,X1,Y1,Z1, not '0,0,0,1,1,1,'"},
        {{"general", "--bounds", "0,0,0,1,1,1", "--scene", "cell", "-o", "p.csv"},
         "--scene and --bounds both give the world box: choose one"},
        {{"general", "--fly", "-o", "p.csv"}, "unknown option '--fly'"},
        {{"general", "translation", "-o", "p.csv"}, "unexpected argument 'translation'"},
    };
    for (const auto& [args, expected] : bad) {
        GenPathOptions g;
        EXPECT_EQ(parseGenPathOptions(args, g).error.value_or(""), expected);
    }
    GenPathOptions h;
    EXPECT_TRUE(parseGenPathOptions(Args{"--help"}, h).help);
}

TEST(ExportRequest, ValuesAndChecks) {
    ExportRequest r;
    const Args good{"--seed=3", "cell", "--output", "c.glb", "--hierarchy", "rebuilt"};
    EXPECT_FALSE(parseExportRequest(good, "usage", HierarchyOption::Accepted, r).error);
    EXPECT_EQ(r.scene, "cell");
    EXPECT_EQ(r.output, "c.glb");
    EXPECT_EQ(r.seed, 3u);
    EXPECT_EQ(r.hierarchy, HierarchyKind::Rebuilt);
    const std::pair<Args, std::string> bad[] = {
        {{"cell"}, "missing -o FILE"},
        {{"-o", "c.glb"}, "missing SCENE (a built-in name or a .gltf/.glb file)"},
        {{"cell", "-o"}, "-o needs a value"},
        {{"cell", "-o", "c.glb", "--seed", "x1"}, "--seed must be a whole number >= 0, not 'x1'"},
        {{"cell", "-o", "c.glb", "--bogus"}, "unknown option '--bogus'"},
        {{"cell", "-o", "a.glb", "--output", "b.glb"}, "--output is given twice; it takes one value"},
        {{"factroy", "-o", "c.glb", "--seed", "3"}, "factroy: not a built-in scene name or a .gltf/.glb file"},
        {{"m.gltf", "-o", "c.glb", "--seed", "3"}, "m.gltf: no such file"},
    };
    for (const auto& [args, expected] : bad) {
        ExportRequest e;
        EXPECT_EQ(parseExportRequest(args, "usage", HierarchyOption::Accepted, e).error.value_or(""), expected);
    }
    {
        // --seed with a scene file: nothing would use it.
        std::ofstream("seeded-file.gltf") << "{}";
        ExportRequest file;
        EXPECT_EQ(parseExportRequest(Args{"seeded-file.gltf", "-o", "c.glb", "--seed", "3"}, "usage",
                                     HierarchyOption::Accepted, file)
                      .error.value_or(""),
                  "--seed generates a built-in scene; seeded-file.gltf is a file");
        std::remove("seeded-file.gltf");
    }
    ExportRequest dash;
    EXPECT_FALSE(parseExportRequest(Args{"-o", "x.glb", "--", "-cell"}, "usage", HierarchyOption::Accepted, dash).error);
    EXPECT_EQ(dash.scene, "-cell");
    // export-gltf writes binary glTF only: a name that says otherwise is refused, any case allowed.
    ExportRequest named;
    EXPECT_EQ(parseExportRequest(Args{"cell", "-o", "c.gltf"}, "usage", HierarchyOption::Refused, named, ".glb")
                  .error.value_or(""),
              "-o c.gltf: this writes a .glb file; the name must end in .glb");
    EXPECT_FALSE(parseExportRequest(Args{"cell", "-o", "C.GLB"}, "usage", HierarchyOption::Refused, named, ".glb").error);
    // export-gltf writes the authored nodes whatever --hierarchy says: there it is refused.
    ExportRequest glb;
    EXPECT_EQ(parseExportRequest(Args{"cell", "-o", "c.glb", "--hierarchy", "rebuilt"}, "usage",
                                 HierarchyOption::Refused, glb)
                  .error.value_or(""),
              "unknown option '--hierarchy'");
}

}  // namespace
}  // namespace vfc
