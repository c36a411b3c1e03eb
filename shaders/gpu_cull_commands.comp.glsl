#version 430 core
// GPU-driven culling, pass 4 (docs/drawing.md): one thread per leaf. A surviving leaf writes one
// DrawElementsIndirectCommand per entry (instanceCount 1) at its slot: its position among all
// surviving entries (the scan) shifted into its run's region. Positions follow the leaf order, so
// each run's commands come out in exactly the per-leaf draw order. The command's baseInstance is
// its slot, whose instance entry holds the draw item (read by scene.vert.glsl's VFC_INDIRECT).
layout(local_size_x = 256) in;  // kGpuCullGroupSize

struct Entry {
    uint count, firstIndex;
    int baseVertex;
    uint drawItem;
};
struct Command {
    uint count, instanceCount, firstIndex;
    int baseVertex;
    uint baseInstance;
};
layout(std430, binding = 0) readonly buffer EntryBegin { uint entryBegin[]; };
layout(std430, binding = 1) readonly buffer Offsets { uint offsets[]; };
layout(std430, binding = 2) readonly buffer Entries { Entry entries[]; };
layout(std430, binding = 3) readonly buffer EntryRun { uint entryRun[]; };
layout(std430, binding = 4) readonly buffer RunShift { uint runShift[]; };
layout(std430, binding = 5) writeonly buffer Commands { Command commands[]; };
layout(std430, binding = 6) writeonly buffer Instances { uint instances[]; };

uniform uint uLeafCount;

void main() {
    uint leaf = gl_GlobalInvocationID.x;
    if (leaf >= uLeafCount || offsets[leaf + 1u] == offsets[leaf]) return;
    uint position = offsets[leaf];
    for (uint e = entryBegin[leaf]; e < entryBegin[leaf + 1u]; ++e, ++position) {
        uint slot = position + runShift[entryRun[e]];
        Entry en = entries[e];
        commands[slot] = Command(en.count, 1u, en.firstIndex, en.baseVertex, slot);
        instances[slot] = en.drawItem;
    }
}
