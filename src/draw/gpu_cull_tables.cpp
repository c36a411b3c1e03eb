#include "draw/gpu_cull_tables.h"

#include "draw/leaf_draw_items.h"

namespace vfc {

GpuLeafBox gpuLeafBox(const Aabb& b) {
    const float keep = b.empty() || !isFinite(b) ? 1.0f : 0.0f;
    return {{b.min.x, b.min.y, b.min.z, keep}, {b.max.x, b.max.y, b.max.z, 0.0f}};
}

GpuCullTables buildGpuCullTables(const Scene& scene, const SceneHierarchy& h, bool splitByTexture) {
    GpuCullTables t;
    const uint32_t leaves = h.bvh.leafCount();
    t.leafBoxes.reserve(leaves);
    t.leafEntryBegin.reserve(size_t{leaves} + 1);
    t.leafTriangles.reserve(leaves);
    for (uint32_t leaf = 0; leaf < leaves; ++leaf) {
        t.leafBoxes.push_back(gpuLeafBox(h.bvh.aabb[h.bvh.leafNode[leaf]]));
        t.leafEntryBegin.push_back(static_cast<uint32_t>(t.entries.size()));
        uint32_t triangles = 0;
        forEachLeafDrawItem(scene, h, leaf, leaf + 1, [&](uint32_t, const DrawItem& d) {
            const auto item = static_cast<uint32_t>(&d - scene.drawItems.data());
            t.entries.push_back({d.indexCount, d.firstIndex, static_cast<int32_t>(d.baseVertex), item});
            triangles += d.indexCount / 3;
            const int32_t texture = splitByTexture ? scene.materials[d.material].texture : -1;
            GpuCullRun* run = t.runs.empty() ? nullptr : &t.runs.back();
            if (!run || (texture >= 0 && run->texture >= 0 && texture != run->texture)) {
                t.runs.push_back({leaf, static_cast<uint32_t>(t.entries.size() - 1), 0, -1});
                run = &t.runs.back();
            }
            if (texture >= 0) run->texture = texture;
            ++run->entryCount;
            t.entryRun.push_back(static_cast<uint32_t>(t.runs.size() - 1));
        });
        t.leafTriangles.push_back(triangles);
    }
    t.leafEntryBegin.push_back(static_cast<uint32_t>(t.entries.size()));
    if (t.runs.empty()) t.runs.push_back({0, 0, 0, -1});
    return t;
}

}  // namespace vfc
