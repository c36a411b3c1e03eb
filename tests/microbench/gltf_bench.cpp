// glTF import timings: file read, tinygltf parse, validation, decoding, chunking and both culling
// hierarchies (authored + rebuilt), for the two ~120-180k triangle models in ../shared/models.
// Target: <= 300 ms each on the 2-core VM.

#include "scene/gltf/gltf_importer.h"

#include <benchmark/benchmark.h>

#include <filesystem>

namespace {

void importModel(benchmark::State& state, const char* relative) {
    const std::filesystem::path file = std::filesystem::path(VFC_SHARED_DIR) / "models" / relative;
    if (!std::filesystem::exists(file)) {
        state.SkipWithError(("skipped: " + file.string() + " not found").c_str());
        return;
    }
    vfc::GltfImportStats stats;
    for (auto _ : state) {
        vfc::Scene scene;
        std::vector<std::string> warnings;
        if (auto err = vfc::importGltf(file, scene, warnings, &stats)) {
            state.SkipWithError(err->c_str());
            return;
        }
        benchmark::DoNotOptimize(scene.rebuilt.bvh.nodeCount());
    }
    state.counters["triangles"] = static_cast<double>(stats.instancedTriangles);
    state.counters["chunks"] = static_cast<double>(stats.chunks);
}

void BM_ImportDreamApartment(benchmark::State& s) { importModel(s, "dream-apartment/dream-apartment.gltf"); }
void BM_Import2CylinderEngine(benchmark::State& s) { importModel(s, "2CylinderEngine/2CylinderEngine.gltf"); }
BENCHMARK(BM_ImportDreamApartment)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Import2CylinderEngine)->Unit(benchmark::kMillisecond);

}  // namespace
