#pragma once
// The static per-hierarchy data of GPU-driven culling (`--submit gpu`, docs/drawing.md, "GPU-driven
// culling"), built once on the CPU and uploaded as the compute passes' storage buffers. GL-free, so
// the layout the shaders read and the rule splitting texture runs are tested without a context.
// The std430 layouts below are those of shaders/gpu_cull_*.comp.glsl.

#include "vfc/scene/scene.h"

#include <cstdint>
#include <vector>

namespace vfc {

// Threads per work group of the per-leaf passes, and elements one scan work group scans (the
// shaders' local_size_x and kScanBlock; gpu_cull_scan.comp.glsl: 512 threads, 2 elements each).
inline constexpr uint32_t kGpuCullGroupSize = 256;
inline constexpr uint32_t kGpuScanBlock = 1024;
// Storage blocks the busiest compute pass binds (the leaf test: boxes, entry offsets, triangles,
// input ranges, counts, flags, statistics).
inline constexpr int64_t kGpuCullComputeBlocks = 7;

// A leaf's world box as the leaf test reads it: min.w = 1 marks a box that must never be culled
// (empty or not finite), so the shader needs no NaN or emptiness logic of its own.
struct GpuLeafBox {
    float min[4], max[4];
};
// One draw item with indices, in forEachLeafDrawItem's order: the command the compaction writes
// for it when its leaf survives (instanceCount 1), and the draw item its instance entry names.
struct GpuCullEntry {
    uint32_t count, firstIndex;
    int32_t baseVertex;
    uint32_t drawItem;
};
// A texture run: consecutive entries that one multi-draw call can draw with one texture bound. The
// compacted commands of run r occupy [firstEntry, firstEntry + count) of the command buffer (its
// region, sized for every entry of the run), so each call's offset is known on the CPU.
struct GpuCullRun {
    uint32_t firstLeaf, firstEntry, entryCount;
    int32_t texture;  // scene texture index; -1 when no entry of the run samples one
};
static_assert(sizeof(GpuLeafBox) == 32 && sizeof(GpuCullEntry) == 16 && sizeof(GpuCullRun) == 16,
              "the std430 sizes of the compute shaders' records");

struct GpuCullTables {
    std::vector<GpuLeafBox> leafBoxes;       // per leaf: h.bvh.aabb[h.bvh.leafNode[leaf]]
    std::vector<uint32_t> leafEntryBegin;    // leafCount + 1: the leaf's entries are [begin[l], begin[l+1])
    std::vector<uint32_t> leafTriangles;     // per leaf: triangles of its entries
    std::vector<GpuCullEntry> entries;
    std::vector<uint32_t> entryRun;          // per entry: its run
    std::vector<GpuCullRun> runs;            // at least one, in entry order
};

// The record of a leaf whose box is `b` (also when objects moved: GpuCuller::leafBoxesChanged).
[[nodiscard]] GpuLeafBox gpuLeafBox(const Aabb& b);

// With splitByTexture, runs split exactly where CommandListBuilder splits batches over all leaves
// (a textured entry whose texture differs from the run's; untextured entries join any run); else
// one run. Culling only removes entries from runs, so drawing each run's survivors in run order
// draws every surviving item in the per-leaf order with the texture the per-leaf path binds.
[[nodiscard]] GpuCullTables buildGpuCullTables(const Scene& scene, const SceneHierarchy& h, bool splitByTexture);

}  // namespace vfc
