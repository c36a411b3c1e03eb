#version 430 core
// GPU-driven culling, pass 3 (docs/drawing.md): one thread per texture run. From the scanned
// entry counts, the surviving entries before the run's first entry (base) give the run's draw
// count, which the multi-draw call reads from stats[4 + run], and the shift from an entry's
// position among all survivors to its slot in the run's region of the command buffer.
layout(local_size_x = 64) in;

struct Run {
    uint firstLeaf, firstEntry, entryCount;
    int texture;
};
layout(std430, binding = 0) readonly buffer Runs { Run runs[]; };
layout(std430, binding = 1) readonly buffer EntryBegin { uint entryBegin[]; };
layout(std430, binding = 2) readonly buffer Offsets { uint offsets[]; };  // the scan: leafCount + 1
layout(std430, binding = 3) writeonly buffer RunShift { uint runShift[]; };
layout(std430, binding = 4) buffer Stats { uint stats[]; };  // 3: commands, 4 + r: run r's count

uniform uint uRunCount;
uniform uint uLeafCount;

uint base(uint r) {
    if (r == uRunCount) return offsets[uLeafCount];
    uint leaf = runs[r].firstLeaf;
    // The run may start inside its first leaf; those earlier entries count when the leaf survives.
    bool survives = offsets[leaf + 1u] > offsets[leaf];
    return offsets[leaf] + (survives ? runs[r].firstEntry - entryBegin[leaf] : 0u);
}

void main() {
    uint r = gl_GlobalInvocationID.x;
    if (r >= uRunCount) return;
    uint b = base(r);
    stats[4u + r] = base(r + 1u) - b;
    runShift[r] = runs[r].firstEntry - b;
    if (r == 0u) stats[3] = offsets[uLeafCount];
}
