#include "gl/gpu_scan.h"

#include "draw/gpu_cull_tables.h"
#include "gl/gl_loader.h"

namespace vfc {

namespace {
uint32_t blocks(uint32_t count) { return (count + kGpuScanBlock - 1) / kGpuScanBlock; }
}  // namespace

GpuScan::~GpuScan() { destroy(); }

void GpuScan::destroy() {
    if (!sums_.empty()) glDeleteBuffers(static_cast<GLsizei>(sums_.size()), sums_.data());
    sums_.clear();
    capacity_ = 0;
    bytes_ = 0;
}

bool GpuScan::init(std::string& error) {
    if (!scan_.buildCompute("gpu_cull_scan.comp.glsl", error) || !add_.buildCompute("gpu_cull_scan_add.comp.glsl", error))
        return false;
    scanCount_ = scan_.uniform("uCount");
    addCount_ = add_.uniform("uCount");
    return true;
}

void GpuScan::reserve(uint32_t count) {
    if (count <= capacity_) return;
    destroy();
    capacity_ = count;
    // A shorter scan needs no more levels, and no more blocks per level, than this one. The top
    // level is one block, whose total (the grand total) goes into a buffer nobody reads.
    for (uint32_t n = blocks(count);; n = blocks(n)) {
        GLuint b = 0;
        glGenBuffers(1, &b);
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, b);
        glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr{n} * 4, nullptr, GL_DYNAMIC_COPY);
        bytes_ += uint64_t{n} * 4;
        sums_.push_back(b);
        if (n <= 1) break;
    }
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
}

void GpuScan::run(uint32_t buffer, uint32_t count) {
    // Up: level k scans its blocks and writes their totals into sums_[k], the data of level k + 1.
    std::vector<uint32_t> counts;
    for (uint32_t c = count; c > 0; c = blocks(c)) {
        counts.push_back(c);
        if (c <= kGpuScanBlock) break;
    }
    auto pass = [&](const ShaderProgram& program, int32_t uCount, size_t k) {
        program.use();
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, k == 0 ? buffer : sums_[k - 1]);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, sums_[k]);
        glUniform1ui(uCount, counts[k]);
        glDispatchCompute(blocks(counts[k]), 1, 1);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    };
    for (size_t k = 0; k < counts.size(); ++k) pass(scan_, scanCount_, k);
    // Down: level k's blocks get the scanned totals of level k + 1 (the top level is whole already).
    for (size_t k = counts.size(); k-- > 1;) pass(add_, addCount_, k - 1);
}

}  // namespace vfc
