#pragma once
// Opening a scene while the viewer runs: the load (parse, decode, hierarchy build, validation)
// happens on a background thread so the window keeps drawing the old scene and can say what it
// is doing. The loaded Scene comes back through a future; the GPU upload and the swap are left
// to the main thread. One load at a time.

#include "vfc/scene/scene.h"

#include <chrono>
#include <future>
#include <optional>
#include <string>
#include <vector>

namespace vfc {

struct SceneLoadResult {
    std::string file;
    Scene scene;
    std::vector<std::string> warnings;
    std::optional<std::string> error;  // set: the load failed ("FILE: reason"), `scene` is unusable
    double seconds = 0.0;
};

class SceneLoadJob {
public:
    SceneLoadJob() = default;
    SceneLoadJob(const SceneLoadJob&) = delete;
    SceneLoadJob& operator=(const SceneLoadJob&) = delete;
    // Waits for a load still running: the importer cannot be interrupted, and the thread must not
    // outlive the viewer.
    ~SceneLoadJob();

    // Starts loading `file` (a .gltf/.glb path or a built-in name). False when a load is running.
    bool start(const std::string& file);
    // A load was started and its result has not been taken yet.
    [[nodiscard]] bool running() const { return result_.valid(); }
    [[nodiscard]] const std::string& file() const { return file_; }
    [[nodiscard]] double elapsedSeconds() const;
    // The result once the load has finished (the job is idle again afterwards); nothing before.
    [[nodiscard]] std::optional<SceneLoadResult> takeFinished();

private:
    std::future<SceneLoadResult> result_;
    std::string file_;
    std::chrono::steady_clock::time_point started_;
};

}  // namespace vfc
