#version 430 core
// GPU-driven culling, the scan (docs/drawing.md): an exclusive prefix sum, in place, of each block
// of 1024 elements (kGpuScanBlock) in shared memory (Blelloch: up-sweep, then down-sweep), writing
// each block's total to sums[block]. gl/gpu_scan.cpp scans the sums the same way and adds them back
// (gpu_cull_scan_add.comp.glsl), level by level, so any length scans.
layout(local_size_x = 512) in;

layout(std430, binding = 0) buffer Data { uint data[]; };
layout(std430, binding = 1) writeonly buffer Sums { uint sums[]; };
uniform uint uCount;

shared uint s[1024];

uint load(uint i) { return i < uCount ? data[i] : 0u; }

void main() {
    uint t = gl_LocalInvocationID.x;
    uint base = gl_WorkGroupID.x * 1024u;
    s[2u * t] = load(base + 2u * t);
    s[2u * t + 1u] = load(base + 2u * t + 1u);
    uint offset = 1u;
    for (uint d = 512u; d > 0u; d >>= 1u) {
        barrier();
        if (t < d) s[offset * (2u * t + 2u) - 1u] += s[offset * (2u * t + 1u) - 1u];
        offset *= 2u;
    }
    barrier();
    if (t == 0u) {
        sums[gl_WorkGroupID.x] = s[1023];
        s[1023] = 0u;
    }
    for (uint d = 1u; d < 1024u; d *= 2u) {
        offset >>= 1u;
        barrier();
        if (t < d) {
            uint ai = offset * (2u * t + 1u) - 1u, bi = offset * (2u * t + 2u) - 1u;
            uint left = s[ai];
            s[ai] = s[bi];
            s[bi] += left;
        }
    }
    barrier();
    if (base + 2u * t < uCount) data[base + 2u * t] = s[2u * t];
    if (base + 2u * t + 1u < uCount) data[base + 2u * t + 1u] = s[2u * t + 1u];
}
