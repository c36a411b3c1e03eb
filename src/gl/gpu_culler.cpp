#include "gl/gpu_culler.h"

#include "draw/indirect_commands.h"
#include "gl/gl_loader.h"

#include <algorithm>

namespace vfc {

namespace {

// Stats words before the per-run draw counts (gpu_cull_leaves.comp.glsl, gpu_cull_runs.comp.glsl).
constexpr uint32_t kStatsHeader = 4;

GLuint storage(const void* data, size_t bytes, uint64_t& total) {
    GLuint b = 0;
    glGenBuffers(1, &b);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, b);
    // Never empty: a bound block must have storage, even for a scene without draw items.
    bytes = std::max<size_t>(bytes, 16);
    glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(bytes), data, data ? GL_STATIC_DRAW : GL_DYNAMIC_COPY);
    total += bytes;
    return b;
}

template <class T>
GLuint storage(const std::vector<T>& v, uint64_t& total) {
    return storage(v.data(), v.size() * sizeof(T), total);
}

void bindBlocks(std::initializer_list<GLuint> buffers) {
    GLuint binding = 0;
    for (GLuint b : buffers) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding++, b);
}

GLuint groups(uint64_t threads, uint32_t groupSize) { return static_cast<GLuint>((threads + groupSize - 1) / groupSize); }

void readBuffer(GLuint buffer, size_t bytes, void* out) {
    glBindBuffer(GL_COPY_READ_BUFFER, buffer);
    glGetBufferSubData(GL_COPY_READ_BUFFER, 0, static_cast<GLsizeiptr>(bytes), out);
    glBindBuffer(GL_COPY_READ_BUFFER, 0);
}

}  // namespace

// One hierarchy's buffers: the static tables, and the per-frame outputs sized for every leaf and
// entry (the most a frame can keep).
struct GpuCuller::Tables {
    const SceneHierarchy* h = nullptr;
    uint32_t leafCount = 0;
    std::vector<GpuCullRun> runs;
    GLuint boxes = 0, entryBegin = 0, triangles = 0, entries = 0, entryRun = 0, runTable = 0;
    GLuint counts = 0, flags = 0, runShift = 0, commands = 0, instances = 0, stats = 0;
    uint64_t bytes = 0;
    Tables(const Scene& scene, const SceneHierarchy& hierarchy, bool splitByTexture) : h(&hierarchy) {
        const GpuCullTables t = buildGpuCullTables(scene, hierarchy, splitByTexture);
        leafCount = hierarchy.bvh.leafCount();
        runs = t.runs;
        boxes = storage(t.leafBoxes, bytes);
        entryBegin = storage(t.leafEntryBegin, bytes);
        triangles = storage(t.leafTriangles, bytes);
        entries = storage(t.entries, bytes);
        entryRun = storage(t.entryRun, bytes);
        runTable = storage(t.runs, bytes);
        counts = storage(nullptr, (size_t{leafCount} + 1) * 4, bytes);
        flags = storage(nullptr, size_t{leafCount} * 4, bytes);
        runShift = storage(nullptr, runs.size() * 4, bytes);
        commands = storage(nullptr, t.entries.size() * sizeof(IndirectCommand), bytes);
        instances = storage(nullptr, t.entries.size() * 4, bytes);
        stats = storage(nullptr, (kStatsHeader + runs.size()) * 4, bytes);
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    }
    ~Tables() {
        const GLuint all[] = {boxes, entryBegin, triangles, entries, entryRun, runTable,
                              counts, flags, runShift, commands, instances, stats};
        glDeleteBuffers(static_cast<GLsizei>(std::size(all)), all);
    }
    Tables(const Tables&) = delete;
    Tables& operator=(const Tables&) = delete;
};

GpuCuller::GpuCuller() = default;

GpuCuller::~GpuCuller() {
    if (ranges_) glDeleteBuffers(1, &ranges_);
}

bool GpuCuller::init(std::string& error) {
    if (!leaves_.buildCompute("gpu_cull_leaves.comp.glsl", error) || !runs_.buildCompute("gpu_cull_runs.comp.glsl", error) ||
        !commands_.buildCompute("gpu_cull_commands.comp.glsl", error) || !scan_.init(error))
        return false;
    uLeaves_ = {leaves_.uniform("uLeafCount"), leaves_.uniform("uRangeCount"), leaves_.uniform("uPlanes")};
    uRunsRunCount_ = runs_.uniform("uRunCount");
    uRunsLeafCount_ = runs_.uniform("uLeafCount");
    uCommandsLeafCount_ = commands_.uniform("uLeafCount");
    glGenBuffers(1, &ranges_);
    hasDrawCount_ = GLAD_GL_ARB_indirect_parameters != 0;
    return true;
}

GpuCuller::Tables& GpuCuller::tablesFor(const Scene& scene, const SceneHierarchy& h, bool splitByTexture) {
    for (auto& t : tables_)
        if (t && t->h == &h) return *t;
    auto& slot = tables_[tables_[0] ? 1 : 0];
    slot = std::make_unique<Tables>(scene, h, splitByTexture);
    scan_.reserve(slot->leafCount + 1);
    return *slot;
}

void GpuCuller::dispatch(const Tables& t, std::span<const LeafRange> ranges, const Frustum& frustum) {
    // The frame's only uploads: the input ranges (orphaning the previous frame's) and the planes.
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, ranges_);
    glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(std::max<size_t>(ranges.size(), 1) * sizeof(LeafRange)),
                 nullptr, GL_STREAM_DRAW);
    if (!ranges.empty())
        glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, static_cast<GLsizeiptr>(ranges.size() * sizeof(LeafRange)),
                        ranges.data());
    const uint32_t zero[kStatsHeader] = {};
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, t.stats);
    glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(zero), zero);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    float planes[kPlaneCount][4];
    for (int p = 0; p < kPlaneCount; ++p) {
        const Plane& pl = frustum.planes[p];
        // The slack folded into d as the CPU cullers fold it (vfc_frame.h's dOut).
        planes[p][0] = pl.n.x, planes[p][1] = pl.n.y, planes[p][2] = pl.n.z, planes[p][3] = pl.d - frustum.slack;
    }

    leaves_.use();
    glUniform1ui(uLeaves_.leafCount, t.leafCount);
    glUniform1ui(uLeaves_.rangeCount, static_cast<GLuint>(ranges.size()));
    glUniform4fv(uLeaves_.planes, kPlaneCount, &planes[0][0]);
    bindBlocks({t.boxes, t.entryBegin, t.triangles, ranges_, t.counts, t.flags, t.stats});
    glDispatchCompute(groups(uint64_t{t.leafCount} + 1, kGpuCullGroupSize), 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);

    scan_.run(t.counts, t.leafCount + 1);

    runs_.use();
    glUniform1ui(uRunsRunCount_, static_cast<GLuint>(t.runs.size()));
    glUniform1ui(uRunsLeafCount_, t.leafCount);
    bindBlocks({t.runTable, t.entryBegin, t.counts, t.runShift, t.stats});
    glDispatchCompute(groups(t.runs.size(), 64), 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);

    commands_.use();
    glUniform1ui(uCommandsLeafCount_, t.leafCount);
    bindBlocks({t.entryBegin, t.counts, t.entries, t.entryRun, t.runShift, t.commands, t.instances});
    glDispatchCompute(groups(t.leafCount, kGpuCullGroupSize), 1, 1);
    // The commands and draw counts are read by the draw calls, the instance entries as a vertex
    // attribute, the statistics and flags by read-backs.
    glMemoryBarrier(GL_COMMAND_BARRIER_BIT | GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT |
                    GL_BUFFER_UPDATE_BARRIER_BIT);
}

void GpuCuller::dropTables() {
    latest_ = nullptr;
    for (auto& t : tables_) t.reset();
}

void GpuCuller::leafBoxesChanged(const SceneHierarchy& h, std::span<const uint32_t> changed) {
    for (auto& t : tables_) {
        if (!t || t->h != &h) continue;
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, t->boxes);
        for (const uint32_t node : changed) {
            if (!h.bvh.isLeaf(node)) continue;
            const GpuLeafBox box = gpuLeafBox(h.bvh.aabb[node]);
            glBufferSubData(GL_SHADER_STORAGE_BUFFER, static_cast<GLintptr>(h.bvh.leafBegin[node] * sizeof(GpuLeafBox)),
                            sizeof box, &box);
        }
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    }
}

void GpuCuller::cull(const Scene& scene, const SceneHierarchy& h, std::span<const LeafRange> ranges,
                     const Frustum& frustum, bool splitByTexture) {
    const Tables& t = tablesFor(scene, h, splitByTexture);
    latest_ = &t;
    latestInput_ = 0;
    for (const LeafRange& r : ranges) latestInput_ += r.end - r.begin;
    readBack_.clear();
    if (t.leafCount != 0) dispatch(t, ranges, frustum);
}

void GpuCuller::draw(const SceneGpu& gpu, const std::function<void(int32_t)>& bindTexture, DrawCounters& counters) {
    if (!latest_ || latest_->leafCount == 0) return;
    const Tables& t = *latest_;
    const bool gpuCount = drawsWithGpuCount();
    if (!gpuCount) {
        // The fallback's one read-back: the statistics and every run's draw count.
        readBack_.resize(kStatsHeader + t.runs.size());
        readBuffer(t.stats, readBack_.size() * 4, readBack_.data());
    }
    gpu.bindIndirect(t.instances, 0);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, t.commands);
    if (gpuCount) glBindBuffer(GL_PARAMETER_BUFFER_ARB, t.stats);
    for (size_t r = 0; r < t.runs.size(); ++r) {
        const GpuCullRun& run = t.runs[r];
        const uint32_t count = gpuCount ? run.entryCount : readBack_[kStatsHeader + r];
        if (count == 0) continue;
        if (bindTexture) bindTexture(run.texture);
        const auto* offset = reinterpret_cast<const void*>(size_t{run.firstEntry} * sizeof(IndirectCommand));
        if (gpuCount)
            glMultiDrawElementsIndirectCountARB(GL_TRIANGLES, GL_UNSIGNED_INT, offset,
                                                static_cast<GLintptr>((kStatsHeader + r) * 4),
                                                static_cast<GLsizei>(count), 0);
        else
            glMultiDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT, offset, static_cast<GLsizei>(count), 0);
        ++counters.drawCalls;
    }
    if (gpuCount) glBindBuffer(GL_PARAMETER_BUFFER_ARB, 0);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
}

void GpuCuller::readCounters(DrawCounters& counters) const {
    if (!latest_) return;
    uint32_t stats[kStatsHeader] = {};
    if (readBack_.size() >= kStatsHeader)
        std::copy_n(readBack_.begin(), kStatsHeader, stats);
    else if (latest_->leafCount != 0)
        readBuffer(latest_->stats, sizeof(stats), stats);
    counters.commands = stats[3];
    counters.triangles = uint64_t{stats[1]} | uint64_t{stats[2]} << 32;
    counters.gpuCulledLeaves = latestInput_ - stats[0];
}

std::vector<uint32_t> GpuCuller::survivingLeaves() const {
    std::vector<uint32_t> out;
    if (!latest_ || latest_->leafCount == 0) return out;
    std::vector<uint32_t> flags(latest_->leafCount);
    readBuffer(latest_->flags, flags.size() * 4, flags.data());
    for (uint32_t leaf = 0; leaf < flags.size(); ++leaf)
        if (flags[leaf]) out.push_back(leaf);
    return out;
}

uint64_t GpuCuller::bufferBytes() const {
    uint64_t bytes = scan_.bufferBytes();
    for (const auto& t : tables_)
        if (t) bytes += t->bytes;
    return bytes;
}

}  // namespace vfc
