// The background frame writer: jobs run in hand-over order, at most `capacity` wait, and the first
// error stops it (later jobs are dropped and every caller learns why).
#include "app/headless/frame_writer.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <vector>

namespace vfc {
namespace {

FrameJob job(int i) {
    FrameJob j;
    j.path = std::to_string(i);
    j.image.width = 1;
    j.image.height = 1;
    j.image.rgba = {static_cast<uint8_t>(i), 0, 0, 255};
    return j;
}

TEST(FrameWriter, RunsJobsInOrderAndFinishesTheQueue) {
    std::vector<std::string> done;  // written by the worker only; read after finish()
    FrameWriter w(2, [&](const FrameJob& j) -> std::optional<std::string> {
        EXPECT_EQ(j.image.rgba[0], static_cast<uint8_t>(std::stoi(j.path)));
        done.push_back(j.path);
        return std::nullopt;
    });
    for (int i = 0; i < 50; ++i) ASSERT_TRUE(w.push(job(i)));
    ASSERT_TRUE(w.finish());
    ASSERT_EQ(done.size(), 50u);
    for (int i = 0; i < 50; ++i) EXPECT_EQ(done[i], std::to_string(i));
    EXPECT_FALSE(w.push(job(50)));  // closed
}

TEST(FrameWriter, TheFirstErrorStopsItAndDropsLaterJobs) {
    std::atomic<int> ran{0};
    FrameWriter w(1, [&](const FrameJob& j) -> std::optional<std::string> {
        ++ran;
        if (j.path == "3") return "cannot write 3";
        return std::nullopt;
    });
    bool refused = false;
    for (int i = 0; i < 100 && !refused; ++i) refused = !w.push(job(i));
    EXPECT_TRUE(refused);
    EXPECT_FALSE(w.finish());
    EXPECT_EQ(w.error(), "cannot write 3");
    EXPECT_EQ(ran.load(), 4);  // 0, 1, 2, 3: nothing after the failure
}

TEST(FrameWriter, DestructionWritesWhatIsQueued) {
    std::atomic<int> ran{0};
    {
        FrameWriter w(4, [&](const FrameJob&) -> std::optional<std::string> {
            ++ran;
            return std::nullopt;
        });
        for (int i = 0; i < 10; ++i) ASSERT_TRUE(w.push(job(i)));
    }
    EXPECT_EQ(ran.load(), 10);
}

}  // namespace
}  // namespace vfc
