#version 430 core
// GPU-driven culling, pass 1 (docs/drawing.md, "GPU-driven culling"): one thread per leaf. A leaf
// survives when it lies in one of the input ranges (the visible set the CPU stages handed over) and
// its world box is not outside any frustum plane by more than the rounding slack. Writes the leaf's
// entry count (0 when culled) for the scan, its flag, and adds to the frame's statistics.
layout(local_size_x = 256) in;  // kGpuCullGroupSize (draw/gpu_cull_tables.h)

struct LeafBox {
    vec4 lo;  // w = 1: never cull (empty or not finite)
    vec4 hi;
};
layout(std430, binding = 0) readonly buffer Boxes { LeafBox boxes[]; };
layout(std430, binding = 1) readonly buffer EntryBegin { uint entryBegin[]; };  // leafCount + 1
layout(std430, binding = 2) readonly buffer Triangles { uint leafTriangles[]; };
layout(std430, binding = 3) readonly buffer Ranges { uvec2 ranges[]; };  // sorted [begin, end)
layout(std430, binding = 4) writeonly buffer Counts { uint counts[]; };  // leafCount + 1: the scan's input
layout(std430, binding = 5) writeonly buffer Flags { uint flags[]; };
// 0: surviving leaves, 1 and 2: triangles (low and high word), then the command pass's totals.
layout(std430, binding = 6) buffer Stats { uint stats[]; };

uniform uint uLeafCount;
uniform uint uRangeCount;
// Outward planes (n, d - slack): a box is outside when its corner nearest the inside has n.x + w > 0.
uniform vec4 uPlanes[6];

shared uint sSurvivors;
shared uint sTriangles;

bool inRanges(uint leaf) {
    uint lo = 0u, hi = uRangeCount;  // the first range beginning after `leaf`
    while (lo < hi) {
        uint mid = (lo + hi) / 2u;
        if (ranges[mid].x <= leaf) lo = mid + 1u;
        else hi = mid;
    }
    return lo > 0u && leaf < ranges[lo - 1u].y;
}

bool outside(LeafBox b) {
    if (b.lo.w != 0.0) return false;
    for (int p = 0; p < 6; ++p) {
        vec4 pl = uPlanes[p];
        vec3 v = mix(b.hi.xyz, b.lo.xyz, greaterThanEqual(pl.xyz, vec3(0.0)));
        // The CPU cullers' expression, in their order and without contraction, so the frustum's
        // slack (sized for exactly this evaluation) bounds its rounding.
        precise float dist = pl.x * v.x + pl.y * v.y + pl.z * v.z + pl.w;
        if (dist > 0.0) return true;
    }
    return false;
}

void main() {
    if (gl_LocalInvocationIndex == 0u) {
        sSurvivors = 0u;
        sTriangles = 0u;
    }
    barrier();
    uint leaf = gl_GlobalInvocationID.x;
    if (leaf < uLeafCount) {
        bool survives = inRanges(leaf) && !outside(boxes[leaf]);
        counts[leaf] = survives ? entryBegin[leaf + 1u] - entryBegin[leaf] : 0u;
        flags[leaf] = survives ? 1u : 0u;
        if (survives) {
            atomicAdd(sSurvivors, 1u);
            atomicAdd(sTriangles, leafTriangles[leaf]);
        }
    } else if (leaf == uLeafCount) {
        counts[leaf] = 0u;  // the exclusive scan's last element becomes the total
    }
    barrier();
    if (gl_LocalInvocationIndex == 0u) {
        atomicAdd(stats[0], sSurvivors);
        uint old = atomicAdd(stats[1], sTriangles);
        if (old + sTriangles < old) atomicAdd(stats[2], 1u);  // carry into the high word
    }
}
