// Result files: written whole or not at all, and never by replacing what is not a plain file (a
// rename over a FIFO, a device or a symbolic link would put a regular file in its place).
#include "app/common/atomic_file.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <iterator>
#include <string>

#include <fcntl.h>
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

// A link to a plain file: its target replaced whole (renamed into place), the link kept; a link to
// nothing yet: its target created.
TEST_F(AtomicFile, WritesThroughASymbolicLinkAndKeepsTheLink) {
    ASSERT_FALSE(writeFileAtomically(path("target.csv"), "old"));
    fs::create_symlink("target.csv", path("link.csv"));
    struct stat before {}, after {};
    ASSERT_EQ(::stat(path("target.csv").c_str(), &before), 0);
    ASSERT_FALSE(writeFileAtomically(path("link.csv"), "new"));
    ASSERT_EQ(::stat(path("target.csv").c_str(), &after), 0);
    EXPECT_NE(before.st_ino, after.st_ino) << "renamed into place, not rewritten where it was";
    EXPECT_TRUE(fs::is_symlink(path("link.csv")));
    EXPECT_EQ(contents(path("target.csv")), "new");
    EXPECT_EQ(entries(), 2u);
    fs::create_symlink("new.csv", path("dangling.csv"));
    ASSERT_FALSE(writeFileAtomically(path("dangling.csv"), "made"));
    EXPECT_TRUE(fs::is_symlink(path("dangling.csv")));
    EXPECT_EQ(contents(path("new.csv")), "made");
    fs::remove(path("dangling.csv"));
    fs::remove(path("new.csv"));
    EXPECT_FALSE(prepareOutputFolder(path("link.csv")));
    EXPECT_FALSE(checkOutputFolder(path("link.csv")));
}

// The write waits for the reader's open, so the order of the two does not matter.
TEST_F(AtomicFile, WritesIntoAFifoAndKeepsIt) {
    ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0600), 0);
    for (const int delayMs : {0, 200}) {  // the reader before the writer, and after it
        auto reader = std::async(std::launch::async, [&] {
            ::usleep(static_cast<useconds_t>(delayMs) * 1000);
            return contents(path("fifo"));
        });
        const auto error = writeFileAtomically(path("fifo"), "through the pipe");
        // A failed write would leave the reader blocked in its open: give it a writer to end.
        if (error) ::close(::open(path("fifo").c_str(), O_WRONLY));
        ASSERT_FALSE(error) << *error;
        EXPECT_EQ(reader.get(), "through the pipe") << delayMs;
    }
    EXPECT_TRUE(fs::is_fifo(path("fifo")));
}

TEST_F(AtomicFile, AFifoThatNothingReadsIsRefusedAfterAWait) {
    ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0600), 0);
    const auto error = writeFileAtomically(path("fifo"), "nobody listens");
    ASSERT_TRUE(error);
    EXPECT_EQ(*error, "cannot write " + path("fifo") + ": no process opened the FIFO to read within 10 s");
    EXPECT_TRUE(fs::is_fifo(path("fifo")));
}

// This process's own stdout, under whatever name: written at its offset, never truncated (a
// shell's `>> log` keeps what it held).
TEST_F(AtomicFile, WritesToItsOwnStdoutWithoutTruncatingIt) {
    const std::string log = path("log.txt");
    { std::ofstream(log) << "kept\n"; }
    std::fflush(stdout);  // what gtest has buffered goes to the real stdout
    const int saved = ::dup(STDOUT_FILENO);
    const int fd = ::open(log.c_str(), O_WRONLY | O_APPEND);
    ASSERT_GE(fd, 0);
    ::dup2(fd, STDOUT_FILENO);
    ::close(fd);
    const auto error = writeFileAtomically("/dev/stdout", "appended\n");
    ::dup2(saved, STDOUT_FILENO);
    ::close(saved);
    ASSERT_FALSE(error) << *error;
    EXPECT_EQ(contents(log), "kept\nappended\n");
    EXPECT_TRUE(fs::is_symlink("/dev/stdout"));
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
