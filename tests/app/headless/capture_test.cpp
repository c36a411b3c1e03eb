// The headless capture driven in-process with a scene of our own: result files, references,
// templates and statistics.
#include "app/headless/headless_capture.h"
#include "gl/image_file.h"
#include "test_scene.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace vfc::test {
namespace {
namespace fs = std::filesystem;

std::string readText(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream ss(text);
    for (std::string line; std::getline(ss, line);) out.push_back(line);
    return out;
}

// A CSV row's fields (the tests' rows hold no quoted commas).
std::vector<std::string> fields(const std::string& row) {
    std::vector<std::string> out(1);
    for (char c : row) {
        if (c == ',')
            out.emplace_back();
        else
            out.back().push_back(c);
    }
    return out;
}

class Capture : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() / ("vfc-capture-" + std::to_string(::getpid()) + "-" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
        // A path orbiting the grid: 3 keyframes, fov in degrees on the last one.
        std::ofstream(dir / "path.csv") << "t,px,py,pz,qx,qy,qz,qw,fov_y\n"
                                           "0,0,4,10,-0.19509,0,0,0.98079,\n"
                                           "1,3,3,8,-0.15,0.2,0.03,0.967,\n"
                                           "2,6,2,4,-0.1,0.45,0.05,0.886,60\n";
        o.backend = HeadlessBackend::OsMesa;
        o.width = 160;
        o.height = 90;
        o.warmup = 1;
        o.quiet = true;
        o.cameraPath = (dir / "path.csv").string();
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir;
    HeadlessOptions o;
    Scene scene = makeCubeGridScene();
};

// Behind an occluder each frame's depth starts from the depth the occluder drew (gl/depth_seed.h)
// with --depth-seed, at the far plane with --no-depth-seed and by default on software GL (the
// tests' OSMesa); the timings' depth_seeded column says which, and the frames are the same.
TEST_F(Capture, SeedsTheFramesDepthFromTheOccluderUnlessToldNotWithTheSameFrames) {
    o.frames = 3;
    o.occluders = {"none", "hiz:cpu", "chc++"};
    auto seededColumn = [&](const fs::path& csv) {
        const auto rows = lines(readText(csv));
        const std::vector<std::string> header = fields(rows.at(0));
        const auto column = size_t(std::find(header.begin(), header.end(), "depth_seeded") - header.begin());
        EXPECT_LT(column, header.size());
        std::string seeded;  // per row: occlusion name and the column's value
        for (size_t i = 1; i < rows.size(); ++i) {
            const std::vector<std::string> f = fields(rows[i]);
            seeded += f.at(2) + "=" + f.at(column) + " ";
        }
        return seeded;
    };
    // Frames into dir/NAME/, timings into dir/NAME.csv; the depth_seeded column of the run.
    auto capture = [&](DepthSeedMode mode, const std::string& name) {
        o.depthSeed = mode;
        o.output = (dir / name / "{occlusion}-{frame}.png").string();
        o.timings = (dir / (name + ".csv")).string();
        EXPECT_EQ(runHeadlessCapture(o, &scene), 0);
        return seededColumn(dir / (name + ".csv"));
    };
    const std::string everyFrame = "none=0 hiz:cpu=1 chc++=1 ", never = "none=0 hiz:cpu=0 chc++=0 ";
    EXPECT_EQ(capture(DepthSeedMode::On, "seeded"), everyFrame + everyFrame + everyFrame);
    EXPECT_EQ(capture(DepthSeedMode::Off, "cleared"), never + never + never);
    EXPECT_EQ(capture(DepthSeedMode::Auto, "auto"), never + never + never) << "software GL: not seeded by default";
    for (const char* occlusion : {"hiz_cpu", "chc++"})
        for (int f = 0; f < 3; ++f) {
            const std::string name = std::string(occlusion) + "-" + std::to_string(f) + ".png";
            EXPECT_EQ(readText(dir / "seeded" / name), readText(dir / "cleared" / name)) << name;
            EXPECT_EQ(readText(dir / "seeded" / name), readText(dir / "seeded" / ("none-" + std::to_string(f) + ".png")))
                << name;
        }
}

TEST_F(Capture, IndirectSubmissionDrawsTheSameFramesInOneCallAndReportsItsBuffers) {
    o.frames = 3;
    o.output = (dir / "per-leaf/{frame}.png").string();
    o.submit = SubmitMode::PerLeaf;
    ASSERT_EQ(runHeadlessCapture(o, &scene), 0);
    o.output = (dir / "indirect/{frame}.png").string();
    o.submit = SubmitMode::Indirect;
    o.timings = (dir / "indirect.csv").string();
    o.summary = (dir / "indirect.json").string();
    ASSERT_EQ(runHeadlessCapture(o, &scene), 0);
    for (int f = 0; f < 3; ++f)
        EXPECT_EQ(readText(dir / "per-leaf" / (std::to_string(f) + ".png")),
                  readText(dir / "indirect" / (std::to_string(f) + ".png")))
            << "frame " << f;
    const auto summary = nlohmann::json::parse(readText(dir / "indirect.json"));
    const auto& ctx = summary.at("context");
    EXPECT_EQ(ctx["submit"], "indirect");
    EXPECT_GT(ctx["memory"]["gpu_stream_bytes"].get<uint64_t>(), 0u);
    EXPECT_EQ(summary["cullers"]["none"]["mean_draw_calls"].get<double>(), 1.0);
    const auto rows = lines(readText(dir / "indirect.csv"));
    ASSERT_EQ(rows.size(), 4u);
    const auto header = fields(rows[0]);
    const auto calls = std::find(header.begin(), header.end(), "draw_calls") - header.begin();
    const auto commands = std::find(header.begin(), header.end(), "draw_commands") - header.begin();
    ASSERT_LT(commands, static_cast<std::ptrdiff_t>(header.size()));
    for (size_t r = 1; r < rows.size(); ++r) {
        EXPECT_EQ(fields(rows[r])[calls], "1") << rows[r];
        // The floor and the cubes are one mesh, neighbours in leaf order: one instanced command.
        EXPECT_EQ(fields(rows[r])[commands], "1") << rows[r];
    }
}

TEST_F(Capture, WritesTimingsSummaryVisibleSetsAndFrames) {
    o.frames = 5;
    o.cullers = {"none", "vfc-aabb:all"};
    o.output = (dir / "frames/{culler}-{frame:03}.png").string();
    o.timings = (dir / "run.csv").string();
    o.summary = (dir / "run.json").string();
    o.dumpVisible = (dir / "vis.csv").string();
    ASSERT_EQ(runHeadlessCapture(o, &scene), 0);

    const auto rows = lines(readText(dir / "run.csv"));
    ASSERT_EQ(rows.size(), 1u + 5 * 2);
    EXPECT_EQ(rows[0],
              "frame,culler,occlusion,t,px,py,pz,qx,qy,qz,qw,fov_y_deg,cull_us,refit_us,draw_ms,frame_ms,submit_ms,gpu_ms,"
              "readback_ms,write_ms,rss_mib,draw_calls,draw_commands,gpu_culled_leaves,triangles_submitted,depth_seeded,nodes_visited,plane_tests,outside,inside,"
              "intersecting,visible_leaves,visible_triangles,coherency_hits,octant_uses,masked_planes,tr_early_outs,"
              "exact_tests,paired_planes,cone_rejects,occ_nodes_tested,occ_nodes_occluded,occ_texels_tested,occ_leaves_removed,occ_triangles_removed,"
              "occ_occluder_leaves,occ_occluder_triangles,occ_occluder_draw_calls,occ_pixel_owners,occ_queries_issued,"
              "occ_queries_waited,occ_ms,occ_depth_pass_ms,occ_pyramid_ms,occ_test_ms");
    EXPECT_TRUE(rows[1].starts_with("0,none,none,0,0,4,10,"));
    EXPECT_TRUE(rows[2].starts_with("0,vfc-aabb:all,none,"));

    const auto summary = nlohmann::json::parse(readText(dir / "run.json"));
    const auto& ctx = summary.at("context");
    for (const char* key : {"gl_vendor", "gl_renderer", "gl_version", "backend", "build_type", "git_revision", "warmup"})
        EXPECT_TRUE(ctx.contains(key)) << key;
    EXPECT_EQ(ctx["backend"], "osmesa");
    EXPECT_EQ(ctx["resolution"]["width"], 160);
    EXPECT_NEAR(ctx["projection"]["aspect"].get<double>(), 160.0 / 90.0, 1e-12);
    EXPECT_EQ(ctx["scene"]["hash_fnv1a64"].get<std::string>().size(), 16u);
    EXPECT_EQ(ctx["camera_path"]["hash_fnv1a64"].get<std::string>().size(), 16u);
    EXPECT_EQ(ctx["gpu_timer"], "unavailable (software renderer)");
    // auto on software GL: one call per item (docs/drawing.md).
    EXPECT_EQ(ctx["submit"], "per-leaf");
    const auto& memory = ctx.at("memory");
    EXPECT_GT(memory.at("scene_cpu_bytes").get<uint64_t>(), 0u);
    EXPECT_GT(memory.at("gpu_scene_bytes").get<uint64_t>(), 0u);
    EXPECT_DOUBLE_EQ(memory.at("scene_cpu_bytes_per_leaf").get<double>(),
                     memory.at("scene_cpu_bytes").get<double>() / scene.authored.bvh.leafCount());
    EXPECT_EQ(memory.at("gpu_stream_bytes"), 0u) << "per-leaf streams nothing";
    EXPECT_EQ(summary["cullers"]["none"]["mean_draw_calls"].get<double>(),
              summary["cullers"]["none"]["mean_draw_commands"].get<double>());
    for (const char* culler : {"none", "vfc-aabb:all"})
        for (const char* stat : {"mean", "median", "p95", "min", "max"}) {
            EXPECT_TRUE(summary["cullers"][culler]["cull_us"].contains(stat)) << culler << " " << stat;
            EXPECT_TRUE(summary["cullers"][culler]["frame_ms"].contains(stat)) << culler << " " << stat;
        }

    const auto vis = lines(readText(dir / "vis.csv"));
    ASSERT_EQ(vis.size(), 1u + 5 * 2);
    EXPECT_EQ(vis[0], "frame,culler,visible_leaves,node_ids");
    for (int f = 0; f < 5; ++f) {
        EXPECT_TRUE(fs::exists(dir / "frames" / ("none-00" + std::to_string(f) + ".png")));
        const auto a = readText(dir / "frames" / ("none-00" + std::to_string(f) + ".png"));
        const auto b = readText(dir / "frames" / ("vfc-aabb_all-00" + std::to_string(f) + ".png"));
        EXPECT_TRUE(a == b) << "culling changed frame " << f;
    }
    // Nothing temporary is left behind.
    for (const auto& e : fs::recursive_directory_iterator(dir))
        EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

TEST_F(Capture, ReferenceMatchesItselfAndReportsAMismatchWithADiff) {
    o.output = (dir / "ref/{frame:02}.png").string();
    ASSERT_EQ(runHeadlessCapture(o, &scene), 0);
    o.output = (dir / "run/{frame:02}.png").string();
    o.reference = (dir / "ref").string();
    o.referenceTolerance = 0;
    o.cullers = {"clip-aabb"};
    EXPECT_EQ(runHeadlessCapture(o, &scene), 0);

    // Spoil one baseline: the run must fail with 1 and write a diff image for that frame only.
    std::string error;
    auto img = readPng((dir / "ref/01.png").string(), error);
    ASSERT_TRUE(img) << error;
    for (size_t i = 0; i < img->rgba.size() / 2; ++i) img->rgba[i] ^= 0x40;
    const auto png = encodePng(*img);
    std::ofstream(dir / "ref/01.png", std::ios::binary).write(reinterpret_cast<const char*>(png.data()), png.size());
    EXPECT_EQ(runHeadlessCapture(o, &scene), 1);
    EXPECT_TRUE(fs::exists(dir / "run/01.diff.png"));
    EXPECT_FALSE(fs::exists(dir / "run/00.diff.png"));
    // A threshold above the spoiled fraction accepts it.
    o.referenceThreshold = 0.6;
    EXPECT_EQ(runHeadlessCapture(o, &scene), 0);
}

TEST_F(Capture, WithoutAPathRendersTheFirstViewpoint) {
    o.cameraPath.clear();
    o.frames = 2;
    o.timings = (dir / "t.csv").string();
    ASSERT_EQ(runHeadlessCapture(o, &scene), 0);
    EXPECT_EQ(lines(readText(dir / "t.csv")).size(), 3u);
}

TEST_F(Capture, BadInputsFailWithTwoAndLeaveNothing) {
    o.cameraPath = (dir / "missing.csv").string();
    o.timings = (dir / "t.csv").string();
    EXPECT_EQ(runHeadlessCapture(o, &scene), 2);
    std::ofstream(dir / "bad.csv") << "t,px,py,pz,qx,qy,qz,qw\n0,1,2\n";
    o.cameraPath = (dir / "bad.csv").string();
    EXPECT_EQ(runHeadlessCapture(o, &scene), 2);
    o.cameraPath = (dir / "path.csv").string();
    std::ofstream(dir / "file") << "x";
    o.output = (dir / "file/{frame}.png").string();
    EXPECT_EQ(runHeadlessCapture(o, &scene), 2);
    o.output = (dir / "no-frame-placeholder.png").string();  // 3 frames into one file
    EXPECT_EQ(runHeadlessCapture(o, &scene), 2);
    EXPECT_FALSE(fs::exists(dir / "t.csv"));
}

}  // namespace
}  // namespace vfc::test
