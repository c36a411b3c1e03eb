#version 330 core
// Scene geometry: one draw item per draw call; its transform arrives as uniforms.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;

uniform mat4 uViewProjection;
uniform mat4 uModel;        // local -> world
uniform mat3 uNormalMatrix; // inverse transpose of uModel's upper 3x3, computed once on the CPU
// World-space plane; what lies on its negative side is clipped (the observer's cut-away). Read
// only while GL_CLIP_DISTANCE0 is enabled.
uniform vec4 uClipPlane;

out vec3 vNormal;
// Every pass that draws scene geometry (colour, item ids, occluder depth) declares this: the same
// expression then gives bit-identical positions, so the passes cover the same pixels at the same
// depths, which exact occlusion relies on (docs/occlusion.md).
invariant gl_Position;
out vec2 vUv;

void main() {
    vNormal = uNormalMatrix * aNormal;
    vUv = aUv;
    vec4 world = uModel * vec4(aPosition, 1.0);
    gl_ClipDistance[0] = dot(uClipPlane, world);
    gl_Position = uViewProjection * world;
}
