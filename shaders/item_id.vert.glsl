#version 330 core
// Position-only geometry, for the item-id oracle and the occluders' depth pass: the position exactly
// as scene.vert.glsl computes it (same inputs, same expression order), with the transform a
// uniform (per-leaf submission) or, in the batched variant (VFC_INDIRECT, docs/drawing.md), read
// through the instance's draw item as scene.vert.glsl reads it. It also hands the draw item's index
// on, for the occluders' depth pass that records which item owns each pixel (depth_ids.frag.glsl).
// The VFC_QUERY_MARGIN variant draws a leaf for an occlusion query (chc++): the same position,
// then moved towards the viewer by uDepthMargin in window depth, so its fragments are the leaf's
// own (the same pixels), each that much in front.
layout(location = 0) in vec3 aPosition;

uniform mat4 uViewProjection;
#ifdef VFC_INDIRECT
layout(location = 3) in uint aDrawItem;
struct TransformRecord {
    mat4 model;
    mat3 normal;
};
layout(std430, binding = 0) readonly buffer DrawRecords { uvec2 drawRecords[]; };  // transform, material
layout(std430, binding = 1) readonly buffer Transforms { TransformRecord transforms[]; };
#else
uniform mat4 uModel;       // local -> world
uniform uint uDrawItem;    // the draw item's index in the scene
#endif
#ifdef VFC_QUERY_MARGIN
uniform float uDepthMargin;
#endif
flat out uint vDrawItem;
// Every pass that draws scene geometry (colour, item ids, occluder depth) declares this: the same
// expression then gives bit-identical positions, so the passes cover the same pixels at the same
// depths, which exact occlusion relies on (docs/occlusion.md).
invariant gl_Position;

void main() {
#ifdef VFC_INDIRECT
    mat4 model = transforms[drawRecords[aDrawItem].x].model;
    vDrawItem = aDrawItem;
#else
    mat4 model = uModel;
    vDrawItem = uDrawItem;
#endif
    vec4 world = model * vec4(aPosition, 1.0);
    gl_Position = uViewProjection * world;
#ifdef VFC_QUERY_MARGIN
    // x, y and w as every pass computes them; window depth is z / w / 2 + 1 / 2: moved by m.
    gl_Position.z -= 2.0 * uDepthMargin * gl_Position.w;
#endif
}
