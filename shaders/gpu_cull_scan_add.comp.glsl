#version 430 core
// GPU-driven culling, the scan's second half (docs/drawing.md): adds the scanned total of the
// blocks before it to every element of a 1024-element block (kGpuScanBlock), turning per-block
// exclusive sums into the whole array's.
layout(local_size_x = 256) in;

layout(std430, binding = 0) buffer Data { uint data[]; };
layout(std430, binding = 1) readonly buffer Sums { uint sums[]; };
uniform uint uCount;

void main() {
    uint add = sums[gl_WorkGroupID.x];
    for (uint k = 0u; k < 4u; ++k) {
        uint i = gl_WorkGroupID.x * 1024u + k * 256u + gl_LocalInvocationID.x;
        if (i < uCount) data[i] += add;
    }
}
