// glTF import timings: file read, tinygltf parse, validation, decoding, chunking and both culling
// hierarchies (authored + rebuilt), for the two ~120-180k triangle models in ../shared/models
// (target: <= 300 ms each on the 2-core VM), and for generated flat files whose root has 10^4 to
// 10^6 children sharing one triangle: the cost per node must stay flat as the file grows.

#include "scene/gltf/gltf_importer.h"

#include <benchmark/benchmark.h>

#include <cmath>

#include <malloc.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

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

// A .gltf whose root node has `children` children on a grid, each placing the same one-triangle
// mesh (embedded as a data URI): the shape of a plant or city model exported node by node.
std::filesystem::path flatFile(int children) {
    const auto file = std::filesystem::temp_directory_path() / ("vfc-flat-" + std::to_string(children) + ".gltf");
    if (std::filesystem::exists(file)) return file;
    std::string json = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"children":[)";
    for (int i = 0; i < children; ++i) (json += i ? "," : "") += std::to_string(i + 1);
    json += "]}";
    const int side = static_cast<int>(std::sqrt(double(children))) + 1;
    for (int i = 0; i < children; ++i)
        json += R"(,{"mesh":0,"translation":[)" + std::to_string(i % side * 2) + ",0," + std::to_string(i / side * 2) + "]}";
    // Three float positions (0,0,0), (1,0,0), (0,1,0) and the indices 0, 1, 2 (uint16, padded).
    json += R"(],"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
            R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},)"
            R"({"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}],)"
            R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],)"
            R"("buffers":[{"byteLength":44,"uri":"data:application/octet-stream;base64,)"
            R"(AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAA="}]})";
    // Under a temporary name first: an interrupted run must not leave a truncated file to reuse.
    const auto temp = file.string() + ".tmp-" + std::to_string(::getpid());
    std::ofstream(temp, std::ios::binary) << json;
    std::filesystem::rename(temp, file);
    return file;
}

// Heap in use: small blocks and the large ones glibc maps on their own.
size_t heapInUse() {
    const struct mallinfo2 m = mallinfo2();
    return m.uordblks + m.hblkhd;
}

void BM_ImportFlatNodes(benchmark::State& state) {
    const int children = static_cast<int>(state.range(0));
    const auto file = flatFile(children);
    double retained = 0.0;
    for (auto _ : state) {
        const size_t before = heapInUse();
        vfc::Scene scene;
        std::vector<std::string> warnings;
        if (auto err = vfc::importGltf(file, scene, warnings)) {
            state.SkipWithError(err->c_str());
            return;
        }
        retained = static_cast<double>(heapInUse() - before);
        benchmark::DoNotOptimize(scene.rebuilt.bvh.nodeCount());
    }
    state.counters["time_per_node"] = benchmark::Counter(children, benchmark::Counter::kIsIterationInvariantRate |
                                                                           benchmark::Counter::kInvert);
    state.counters["scene_bytes_per_node"] = retained / children;  // what the loaded Scene keeps
}

void BM_ImportDreamApartment(benchmark::State& s) { importModel(s, "dream-apartment/dream-apartment.gltf"); }
void BM_Import2CylinderEngine(benchmark::State& s) { importModel(s, "2CylinderEngine/2CylinderEngine.gltf"); }
BENCHMARK(BM_ImportDreamApartment)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Import2CylinderEngine)->Unit(benchmark::kMillisecond);
// 10^4 to 10^6 for the slope; 2 * 10^6 is the size the load targets are set at (docs/benchmarks.md).
// Wall-clock time: large imports build their hierarchies on two threads.
BENCHMARK(BM_ImportFlatNodes)->RangeMultiplier(10)->Range(10000, 1000000)->Arg(2000000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
