#include "camera/path_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace vfc {
namespace {

bool bitEqual(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

void expectBitEqual(const Keyframe& a, const Keyframe& b) {
    EXPECT_TRUE(bitEqual(a.t, b.t));
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(bitEqual(a.pose.position[i], b.pose.position[i])) << i;
    for (int i = 0; i < 4; ++i)
        EXPECT_TRUE(bitEqual(a.pose.orientation[i], b.pose.orientation[i])) << i;
}

CameraPath awkwardPath() {
    CameraPath p;
    // Values that need all 17 digits, tiny and huge magnitudes, negative zero.
    p.keys.push_back(
        {0.0, {{0.1, -0.0, 1e-300}, glm::normalize(glm::dquat(0.3, 0.1, -0.7, 1.0 / 3.0))}, {}});
    p.keys.push_back(
        {1.0 / 3.0, {{123456789.123456789, 2.0 / 3.0, -5e-324}, glm::dquat(1, 0, 0, 0)}, {}});
    p.keys.push_back(
        {std::nextafter(1.0 / 3.0, 1.0),
         {{std::numbers::pi, 1e300, -1.0}, glm::normalize(glm::dquat(-0.5, 0.5, 0.5, -0.5))},
         {}});
    return p;
}

std::optional<std::string> parseError(const std::string& text) {
    CameraPath p;
    return parseCsvPath(text, "p.csv", p);
}

TEST(PathCsv, RoundTripIsBitExact) {
    const CameraPath path = awkwardPath();
    CameraPath back;
    ASSERT_EQ(parseCsvPath(formatCsvPath(path), "x.csv", back), std::nullopt);
    ASSERT_EQ(back.keys.size(), path.keys.size());
    for (size_t i = 0; i < path.keys.size(); ++i) expectBitEqual(back.keys[i], path.keys[i]);
    EXPECT_EQ(formatCsvPath(back), formatCsvPath(path));
}

// The longest keyframe either writer can give: every number negative, with 17 digits and a
// three-digit exponent, the field of view included. Generators cap their frames by this bound
// (kMaxGenPathFrames), so a path they write is one the reader takes.
TEST(PathWriters, NoKeyframeIsLongerThanTheBound) {
    const double x = -1.2345678901234567e-300;
    const CameraPose pose{{x, x, x}, glm::dquat(x, x, x, x)};
    CameraPath path;
    path.keys.push_back({-3.3333333333333333e-301, pose, std::nextafter(0.5, 1.0)});
    path.keys.push_back({-2.2222222222222222e-301, pose, 1.2345678901234567});
    const std::string csv = formatCsvPath(path);
    ASSERT_TRUE(csv.starts_with("t,px,py,pz,qx,qy,qz,qw,fov_y\n")) << csv;
    for (const std::string& keyframes : {csv.substr(csv.find('\n') + 1), formatOsgPath(path)}) {
        int lines = 0;
        for (size_t start = 0, end; (end = keyframes.find('\n', start)) != std::string::npos; start = end + 1, ++lines)
            EXPECT_LE(end + 1 - start, kMaxWrittenKeyframeBytes) << keyframes.substr(start, end - start);
        EXPECT_EQ(lines, 2) << keyframes;
    }
}

TEST(PathCsv, FovColumnIsDegreesAndRoundTrips) {
    CameraPath path = awkwardPath();
    path.keys[0].fovY = 60.0 * std::numbers::pi / 180.0;
    path.keys[2].fovY = 0.7853981633974483;
    const std::string text = formatCsvPath(path);
    EXPECT_EQ(text.substr(0, text.find('\n')), "t,px,py,pz,qx,qy,qz,qw,fov_y");
    EXPECT_NE(text.find(",60\n"), std::string::npos) << text;  // degrees, the shortest spelling
    CameraPath back;
    ASSERT_EQ(parseCsvPath(text, "x.csv", back), std::nullopt);
    ASSERT_TRUE(back.keys[0].fovY && back.keys[2].fovY);
    EXPECT_FALSE(back.keys[1].fovY.has_value());  // empty cell: no fov for that keyframe
    EXPECT_NEAR(*back.keys[0].fovY, *path.keys[0].fovY, 1e-15);
    EXPECT_NEAR(*back.keys[2].fovY, *path.keys[2].fovY, 1e-15);
    for (size_t i = 0; i < path.keys.size(); ++i) expectBitEqual(back.keys[i], path.keys[i]);
}

TEST(PathCsv, AcceptsCrlfCommentsBlankLinesAndNormalizes) {
    const std::string text =
        "# recorded by hand\r\n"
        "t, px, py, pz, qx, qy, qz, qw\r\n"
        "0,1,2,3,0,0,0,2\r\n"
        "# a comment between rows\r\n"
        "0.5,1,2,3,0,0,0,1\r\n"
        "\r\n\r\n";
    CameraPath p;
    ASSERT_EQ(parseCsvPath(text, "p.csv", p), std::nullopt);
    ASSERT_EQ(p.keys.size(), 2u);
    EXPECT_EQ(p.keys[0].pose.orientation, glm::dquat(1, 0, 0, 0));  // (0,0,0,2) normalized
    EXPECT_EQ(p.keys[1].pose.position, glm::dvec3(1, 2, 3));
}

struct Malformed {
    const char* text;
    const char* expected;  // "p.csv:LINE: ..." prefix and a word of the reason
    const char* reason;
};

TEST(PathCsv, MalformedInputNamesFileLineAndReason) {
    const Malformed cases[] = {
        {"", "p.csv: empty", "empty"},
        {"# only a comment\n\n", "p.csv: empty", "empty"},
        {"t,px,py,pz,qx,qy,qz,qw\n", "p.csv:1:", "no keyframes"},
        {"time,x,y,z\n0,0,0,0\n", "p.csv:1:", "header"},
        {"t,px,py,pz,qx,qy,qz,qw\n0,0,0,0,0,0,0,1\n1,0,0,0,0,0,1\n", "p.csv:3:", "columns"},
        {"t,px,py,pz,qx,qy,qz,qw\n0,0,0,0,0,0,0,1,5\n", "p.csv:2:", "columns"},
        {"t,px,py,pz,qx,qy,qz,qw\n\n\n0,0,abc,0,0,0,0,1\n", "p.csv:4:", "not a number"},
        {"t,px,py,pz,qx,qy,qz,qw\n0,0,1.5x,0,0,0,0,1\n", "p.csv:2:", "not a number"},
        {"t,px,py,pz,qx,qy,qz,qw\n0,0,,0,0,0,0,1\n", "p.csv:2:", "not a number"},
        {"t,px,py,pz,qx,qy,qz,qw\n0,0,0,inf,0,0,0,1\n", "p.csv:2:", "finite"},
        {"t,px,py,pz,qx,qy,qz,qw\n0,0,0,nan,0,0,0,1\n", "p.csv:2:", "finite"},
        {"t,px,py,pz,qx,qy,qz,qw\n0,0,0,1e999,0,0,0,1\n", "p.csv:2:", "finite"},
        {"t,px,py,pz,qx,qy,qz,qw\n0,0,0,0,0,0,0,1\n# c\n1,0,0,0,0,0,0,0\n",
         "p.csv:4:", "zero length"},
        {"t,px,py,pz,qx,qy,qz,qw\n0,0,0,0,0,0,0,1\n1,0,0,0,0,0,0,1\n1,0,0,0,0,0,0,1\n",
         "p.csv:4:", "increase"},
        {"t,px,py,pz,qx,qy,qz,qw\n2,0,0,0,0,0,0,1\n1,0,0,0,0,0,0,1\n", "p.csv:3:", "increase"},
        {"t,px,py,pz,qx,qy,qz,qw,fov_y\n0,0,0,0,0,0,0,1,200\n", "p.csv:2:", "fov_y"},
        {"t,px,py,pz,qx,qy,qz,qw,fov_y\n0,0,0,0,0,0,0,1,-5\n", "p.csv:2:", "fov_y"},
        // Each time finite and increasing, but the duration overflows (the sampling divides by it).
        {"t,px,py,pz,qx,qy,qz,qw\n-1e308,0,0,0,0,0,0,1\n0,0,0,0,0,0,0,1\n1e308,0,0,0,0,0,0,1\n", "p.csv:4:",
         "duration is not finite"},
        // Each position finite, the step between two not (the sampling between them overflows).
        {"t,px,py,pz,qx,qy,qz,qw\n0,1e308,0,0,0,0,0,1\n1,-1e308,0,0,0,0,0,1\n", "p.csv:3:", "step is not finite"},
    };
    for (const Malformed& c : cases) {
        const auto e = parseError(c.text);
        ASSERT_TRUE(e.has_value()) << c.text;
        EXPECT_EQ(e->rfind(c.expected, 0), 0u) << *e << "\nfor: " << c.text;
        EXPECT_NE(e->find(c.reason), std::string::npos) << *e;
    }
}

// A quaternion is a direction however long: one whose squared length overflows is normalized
// like any other, not turned into zeros (below 1e-9 it is rounding noise, and refused).
TEST(PathCsv, NormalizesQuaternionsOfAnyLength) {
    CameraPath p;
    ASSERT_EQ(parseCsvPath("t,px,py,pz,qx,qy,qz,qw\n0,0,0,0,1e200,1e200,1e200,1e200\n1,0,0,0,0,0,0,-1e300\n",
                           "p.csv", p),
              std::nullopt);
    ASSERT_EQ(p.keys.size(), 2u);
    for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(p.keys[0].pose.orientation[i], 0.5) << i;
    EXPECT_DOUBLE_EQ(p.keys[1].pose.orientation.w, -1.0);
    EXPECT_EQ(pathError(p), std::nullopt);
    EXPECT_EQ(unitOrientation(glm::dquat(1e-300, 0, 0, 0)).w, 1.0) << "the generators' underflow case";
}

TEST(PathCsv, ColumnNameAppearsInNumberErrors) {
    const auto e = parseError("t,px,py,pz,qx,qy,qz,qw\n0,0,0,0,0,oops,0,1\n");
    ASSERT_TRUE(e);
    EXPECT_NE(e->find("qy"), std::string::npos) << *e;
}

TEST(PathOsg, ParsesAnimationPathText) {
    // As osgGA::AnimationPath::write prints it (precision 15, one control point per line).
    const std::string text =
        "0 -12.5 3 1.7 0 0 0 1\n"
        "0.0166666666666667 -12.4 3.01 1.7 0.0998334166468282 0 0 0.995004165278026\n"
        "\n";
    CameraPath p;
    ASSERT_EQ(parseOsgPath(text, "walk.path", p), std::nullopt);
    ASSERT_EQ(p.keys.size(), 2u);
    EXPECT_DOUBLE_EQ(p.keys[1].t, 0.0166666666666667);
    EXPECT_EQ(p.keys[0].pose.position, glm::dvec3(-12.5, 3, 1.7));
    EXPECT_NEAR(p.keys[1].pose.orientation.x, 0.0998334166468282, 1e-15);
    EXPECT_NEAR(p.keys[1].pose.orientation.w, 0.995004165278026, 1e-15);
    EXPECT_NEAR(glm::length(p.keys[1].pose.orientation), 1.0, 1e-15);
}

TEST(PathOsg, WritesWhatItReadsBackBitForBit) {
    const CameraPath path = awkwardPath();
    std::string text = formatCameraPath("walk.PATH", path);
    EXPECT_TRUE(isOsgPathName("walk.PATH"));
    EXPECT_EQ(text.find(','), std::string::npos) << "OSG text, not CSV: " << text;
    CameraPath back;
    ASSERT_EQ(parseOsgPath(text, "walk.PATH", back), std::nullopt);
    ASSERT_EQ(back.keys.size(), path.keys.size());
    for (size_t i = 0; i < path.keys.size(); ++i) expectBitEqual(back.keys[i], path.keys[i]);
    EXPECT_EQ(formatCameraPath("walk.csv", path), formatCsvPath(path));
    // OSG has no field of view: the poses are written, the fov_y left out (the viewer says so).
    CameraPath withFov = path;
    withFov.keys[1].fovY = 1.0;
    EXPECT_FALSE(hasFieldOfView(path));
    EXPECT_TRUE(hasFieldOfView(withFov));
    EXPECT_EQ(formatCameraPath("walk.path", withFov), formatCameraPath("walk.path", path));
}

TEST(PathOsg, MalformedInputNamesLine) {
    CameraPath p;
    auto e = parseOsgPath("0 0 0 0 0 0 0 1\n1 0 0 0 0 0 1\n", "a.path", p);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->rfind("a.path:2:", 0), 0u) << *e;
    e = parseOsgPath("0 0 0 0 0 0 0 1\n\t0 0 0 0 0 0 0 1\n", "a.path", p);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->rfind("a.path:2:", 0), 0u) << *e;
    EXPECT_NE(e->find("increase"), std::string::npos);
    e = parseOsgPath("   \n", "a.path", p);
    ASSERT_TRUE(e);
    EXPECT_NE(e->find("empty"), std::string::npos);
}

class PathFiles : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() /
               ("vfc_camera_test_" +
                std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::filesystem::path dir_;
};

TEST_F(PathFiles, ReadDispatchesByExtension) {
    const std::string csv = (dir_ / "p.csv").string();
    std::ofstream(csv, std::ios::binary) << formatCsvPath(awkwardPath());
    CameraPath back;
    ASSERT_EQ(readCameraPath(csv, back), std::nullopt);
    EXPECT_EQ(back, awkwardPath());

    const std::string osg = (dir_ / "p.PATH").string();
    std::ofstream(osg) << "0 1 2 3 0 0 0 1\n1 1 2 4 0 0 0 1\n";
    ASSERT_EQ(readCameraPath(osg, back), std::nullopt);
    EXPECT_EQ(back.keys[1].pose.position, glm::dvec3(1, 2, 4));
}

TEST_F(PathFiles, ErrorsNameTheFile) {
    CameraPath p;
    const std::string missing = (dir_ / "missing.csv").string();
    auto e = readCameraPath(missing, p);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->rfind(missing, 0), 0u);
    e = readCameraPath(dir_.string(), p);
    ASSERT_TRUE(e);
    EXPECT_NE(e->find("folder"), std::string::npos);
    const std::string bad = (dir_ / "bad.csv").string();
    std::ofstream(bad) << "t,px,py,pz,qx,qy,qz,qw\n0,0,0,0,0,0,0,1\n1,2\n";
    e = readCameraPath(bad, p);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->rfind(bad + ":3:", 0), 0u) << *e;
}

}  // namespace
}  // namespace vfc
