// Result files: written whole or not at all, and never by replacing what is not a plain file (a
// rename over a FIFO, a device or a symbolic link would put a regular file in its place).
#include "app/common/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <future>
#include <iterator>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

namespace vfc {
namespace {
namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("vfc_atomic_file_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const char* name) const { return (dir_ / name).string(); }
    static std::string contents(const std::string& p) {
        std::ifstream in(p, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }
    size_t entries() const { return static_cast<size_t>(std::distance(fs::directory_iterator(dir_), fs::directory_iterator())); }
    fs::path dir_;
};

TEST_F(AtomicFile, WritesAndReplacesAPlainFileLeavingNoTemporary) {
    ASSERT_FALSE(writeFileAtomically(path("a.csv"), "first"));
    ASSERT_FALSE(writeFileAtomically(path("a.csv"), "second"));
    EXPECT_EQ(contents(path("a.csv")), "second");
    EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFile, WritesThroughASymbolicLinkAndKeepsTheLink) {
    ASSERT_FALSE(writeFileAtomically(path("target.csv"), "old"));
    fs::create_symlink("target.csv", path("link.csv"));
    ASSERT_FALSE(writeFileAtomically(path("link.csv"), "new"));
    EXPECT_TRUE(fs::is_symlink(path("link.csv")));
    EXPECT_EQ(contents(path("target.csv")), "new");
    EXPECT_EQ(entries(), 2u);
    EXPECT_FALSE(prepareOutputFolder(path("link.csv")));
    EXPECT_FALSE(checkOutputFolder(path("link.csv")));
}

TEST_F(AtomicFile, WritesIntoAFifoAndKeepsIt) {
    ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0600), 0);
    auto reader = std::async(std::launch::async, [&] { return contents(path("fifo")); });
    // The reader's open may come after the write's: retry until it has the FIFO open.
    std::optional<std::string> error;
    for (int i = 0; i < 500; ++i) {
        error = writeFileAtomically(path("fifo"), "through the pipe");
        if (!error) break;
        ::usleep(10'000);
    }
    ASSERT_FALSE(error) << *error;
    EXPECT_EQ(reader.get(), "through the pipe");
    EXPECT_TRUE(fs::is_fifo(path("fifo")));
}

TEST_F(AtomicFile, AFifoThatNothingReadsIsRefusedWithoutBlocking) {
    ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0600), 0);
    const auto error = writeFileAtomically(path("fifo"), "nobody listens");
    ASSERT_TRUE(error);
    EXPECT_EQ(*error, "cannot write " + path("fifo") + ": no process reads it");
    EXPECT_TRUE(fs::is_fifo(path("fifo")));
}

TEST_F(AtomicFile, AFolderIsRefused) {
    fs::create_directories(path("sub"));
    const auto error = writeFileAtomically(path("sub"), "x");
    ASSERT_TRUE(error);
    EXPECT_EQ(*error, "cannot write " + path("sub") + ": is a folder");
    EXPECT_TRUE(fs::is_directory(path("sub")));
    EXPECT_TRUE(checkOutputFolder(path("sub")));
}

}  // namespace
}  // namespace vfc
