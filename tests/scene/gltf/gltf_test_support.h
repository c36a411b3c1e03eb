#pragma once
// Shared helpers for the glTF tests: where ../shared is, and the invariants every imported
// scene must satisfy.

#include "generated_corpus.h"
#include "vfc/scene/scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace vfc::test {

#ifdef VFC_SHARED_DIR
// ../shared next to the repository (VFC_SHARED_DIR from CMake, defined only for the tests of
// label shared).
[[nodiscard]] inline std::filesystem::path sharedDir() { return std::filesystem::path(VFC_SHARED_DIR); }

// Skips the calling test, saying so, when ../shared/<sub> is missing.
#define VFC_REQUIRE_SHARED(sub)                                                                        \
    do {                                                                                               \
        if (!std::filesystem::exists(::vfc::test::sharedDir() / (sub)))                                \
            GTEST_SKIP() << "skipped: " << (::vfc::test::sharedDir() / (sub)).string()                 \
                         << " not found (these tests read the shared models next to the repository)"; \
    } while (0)
#endif

// A fresh folder under the system temp dir, named after the running test, removed afterwards.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    [[nodiscard]] const std::filesystem::path& path() const { return path_; }
    // Writes `text` to path()/name (creating folders) and returns the file's path.
    std::filesystem::path write(const std::string& name, const std::string& text) const;

private:
    std::filesystem::path path_;
};

// The draw item's vertices as drawn (transformed to world space in float, as the renderer
// does), one point per index.
[[nodiscard]] std::vector<glm::vec3> worldPoints(const Scene& scene, const DrawItem& item);

// Both hierarchies validate; children are contained in parents (AABB, OBB, sphere); leaf draw
// lists cover every draw item exactly once with the leaf's triangle count; every draw item's
// geometry (transformed) lies inside its leaf's volumes; draw items reference valid data.
void expectConsistentScene(const Scene& scene);

// What loading a damaged file must do: refuse it (one line naming the file, containing
// `reason`), or load it with a warning containing `reason` and a consistent scene.
void expectLoadOutcome(const std::string& file, Outcome outcome, const std::string& reason);

}  // namespace vfc::test
