#version 330 core
// The item-id oracle's geometry pass: the position exactly as scene.vert.glsl computes it (same
// inputs, same expression order), so both passes cover the same pixels at the same depths.
layout(location = 0) in vec3 aPosition;

uniform mat4 uViewProjection;
uniform mat4 uModel;  // local -> world

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    gl_Position = uViewProjection * world;
}
