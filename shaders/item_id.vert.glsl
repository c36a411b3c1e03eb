#version 330 core
// Position-only geometry, for the item-id oracle and the occluders' depth pass: the position exactly
// as scene.vert.glsl computes it (same inputs, same expression order).
layout(location = 0) in vec3 aPosition;

uniform mat4 uViewProjection;
uniform mat4 uModel;  // local -> world
// Every pass that draws scene geometry (colour, item ids, occluder depth) declares this: the same
// expression then gives bit-identical positions, so the passes cover the same pixels at the same
// depths, which exact occlusion relies on (docs/occlusion.md).
invariant gl_Position;

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    gl_Position = uViewProjection * world;
}
