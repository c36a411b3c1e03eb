// Input files (camera paths, scripts) are read whole without ever hanging or filling memory.
#include "camera/whole_file.h"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <future>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace vfc {
namespace {
namespace fs = std::filesystem;

class WholeFile : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("vfc_whole_file_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const char* name) const { return (dir_ / name).string(); }
    fs::path dir_;
};

TEST_F(WholeFile, ReadsAPlainFile) {
    std::ofstream(path("p.csv")) << "t,px\n1,2\n";
    std::string text;
    ASSERT_FALSE(readWholeFile(path("p.csv"), "camera path", 1024, text));
    EXPECT_EQ(text, "t,px\n1,2\n");
}

TEST_F(WholeFile, RefusesFoldersDevicesAndWhatIsTooLarge) {
    std::string text;
    EXPECT_EQ(readWholeFile(dir_.string(), "script", 1024, text).value_or(""),
              dir_.string() + ": is a folder, not a script");
    EXPECT_EQ(readWholeFile("/dev/zero", "camera path", 1024, text).value_or(""),
              "/dev/zero: is a device, not a camera path");
    std::ofstream(path("big.csv")) << std::string(2048, 'x');
    EXPECT_EQ(readWholeFile(path("big.csv"), "camera path", 1024, text).value_or(""),
              path("big.csv") + ": is larger than 1024 bytes, too large for a camera path");
    EXPECT_EQ(readWholeFile(path("missing.csv"), "camera path", 1024, text).value_or(""),
              path("missing.csv") + ": cannot open the camera path (No such file or directory)");
}

// A FIFO that no process writes to would block the open until one does: it is waited on for a
// bounded time, then refused.
TEST_F(WholeFile, AFifoWithoutAWriterIsRefusedAfterAWait) {
    ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0600), 0);
    std::string text;
    EXPECT_EQ(readWholeFile(path("fifo"), "camera path", 1024, text, 200).value_or(""),
              path("fifo") + ": no process wrote to the FIFO within 200 ms");
}

// The writer opens the FIFO when it likes (its open blocks until the reader has opened); the read
// waits for it, so the order of the two opens does not matter.
TEST_F(WholeFile, AFifoIsReadToItsEndAndCapped) {
    std::signal(SIGPIPE, SIG_IGN);  // the capped read closes the FIFO on its writer
    ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0600), 0);
    const auto writeInto = [this](std::string bytes, int delayMs) {
        return std::async(std::launch::async, [this, bytes, delayMs] {
            ::usleep(static_cast<useconds_t>(delayMs) * 1000);
            const int fd = ::open(path("fifo").c_str(), O_WRONLY);
            size_t done = 0;
            while (fd >= 0 && done < bytes.size()) {
                const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
                if (n <= 0) break;
                done += static_cast<size_t>(n);
            }
            if (fd >= 0) ::close(fd);
        });
    };
    for (const int delayMs : {0, 100}) {  // the writer before the reader, and after it
        auto writer = writeInto("a,b\n", delayMs);
        std::string text;
        ASSERT_FALSE(readWholeFile(path("fifo"), "camera path", 1024, text, 10'000));
        writer.get();
        EXPECT_EQ(text, "a,b\n") << delayMs;
    }
    auto flood = writeInto(std::string(4096, 'x'), 0);
    std::string text;
    EXPECT_EQ(readWholeFile(path("fifo"), "camera path", 1024, text, 10'000).value_or(""),
              path("fifo") + ": more than 1024 bytes, too large for a camera path");
    flood.get();
}

}  // namespace
}  // namespace vfc
