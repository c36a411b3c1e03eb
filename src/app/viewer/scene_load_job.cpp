#include "app/viewer/scene_load_job.h"

#include "app/common/scene_source.h"
#include "gl/scene_gpu.h"

#include <new>

namespace vfc {
namespace {

SceneLoadResult load(const std::string& file) {
    const auto t0 = std::chrono::steady_clock::now();
    SceneLoadResult r;
    r.file = file;
    // Nothing may escape the thread: the future would rethrow it on the main thread mid-frame.
    try {
        r.error = loadCliScene(file, r.scene, r.warnings);
        // Checked here, off the main thread, so that the upload there can hardly fail and a bad
        // file never replaces the scene being shown.
        if (!r.error)
            if (const std::string e = validateSceneGeometry(r.scene); !e.empty()) r.error = file + ": " + e;
    } catch (const std::bad_alloc&) {
        r.scene = Scene{};
        r.error = file + ": out of memory while loading";
    } catch (const std::exception& e) {
        r.error = file + ": " + e.what();
        r.scene = Scene{};
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

}  // namespace

SceneLoadJob::~SceneLoadJob() {
    if (result_.valid()) result_.wait();
}

bool SceneLoadJob::start(const std::string& file) {
    if (running()) return false;
    file_ = file;
    started_ = std::chrono::steady_clock::now();
    result_ = std::async(std::launch::async, load, file);
    return true;
}

double SceneLoadJob::elapsedSeconds() const {
    return running() ? std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() : 0.0;
}

std::optional<SceneLoadResult> SceneLoadJob::takeFinished() {
    if (!running() || result_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return std::nullopt;
    return result_.get();
}

}  // namespace vfc
