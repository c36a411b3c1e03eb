#version 330 core
// Scene geometry: one draw item per draw call; its transform arrives as uniforms.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;

uniform mat4 uViewProjection;
uniform mat4 uModel;        // local -> world
uniform mat3 uNormalMatrix; // inverse transpose of uModel's upper 3x3, computed once on the CPU

out vec3 vNormal;
out vec2 vUv;

void main() {
    vNormal = uNormalMatrix * aNormal;
    vUv = aUv;
    gl_Position = uViewProjection * (uModel * vec4(aPosition, 1.0));
}
