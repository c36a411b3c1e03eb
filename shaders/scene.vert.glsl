#version 330 core
// Scene geometry. Per-leaf submission (one draw item per draw call) sets the item's transform and
// material as uniforms; the batched variant (VFC_INDIRECT, docs/drawing.md) reads the same values
// from storage buffers through the draw-item index its instance carries. Both hand the material on
// as flat outputs, so one fragment shader serves both and their pixels are identical.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;

uniform mat4 uViewProjection;
// World-space plane; what lies on its negative side is clipped (the observer's cut-away). Read
// only while GL_CLIP_DISTANCE0 is enabled.
uniform vec4 uClipPlane;

#ifdef VFC_INDIRECT
// The instance's draw item (the command's baseInstance selects it; see draw/indirect_commands.h).
layout(location = 3) in uint aDrawItem;
struct TransformRecord {
    mat4 model;
    mat3 normal;
};
struct MaterialRecord {
    vec4 baseColor;
    uvec4 flags;  // x: has a texture
};
layout(std430, binding = 0) readonly buffer DrawRecords { uvec2 drawRecords[]; };  // transform, material
layout(std430, binding = 1) readonly buffer Transforms { TransformRecord transforms[]; };
layout(std430, binding = 2) readonly buffer Materials { MaterialRecord materials[]; };
#else
uniform mat4 uModel;        // local -> world
uniform mat3 uNormalMatrix; // inverse transpose of uModel's upper 3x3, computed once on the CPU
uniform vec4 uBaseColor;    // linear
uniform bool uHasTexture;
#endif

out vec3 vNormal;
out vec2 vUv;
flat out vec4 vBaseColor;
flat out int vHasTexture;
// Every pass that draws scene geometry (colour, item ids, occluder depth) declares this: the same
// expression then gives bit-identical positions, so the passes cover the same pixels at the same
// depths, which exact occlusion relies on (docs/occlusion.md).
invariant gl_Position;

void main() {
#ifdef VFC_INDIRECT
    uvec2 record = drawRecords[aDrawItem];
    mat4 model = transforms[record.x].model;
    mat3 normalMatrix = transforms[record.x].normal;
    vBaseColor = materials[record.y].baseColor;
    vHasTexture = int(materials[record.y].flags.x);
#else
    mat4 model = uModel;
    mat3 normalMatrix = uNormalMatrix;
    vBaseColor = uBaseColor;
    vHasTexture = uHasTexture ? 1 : 0;
#endif
    vNormal = normalMatrix * aNormal;
    vUv = aUv;
    vec4 world = model * vec4(aPosition, 1.0);
    gl_ClipDistance[0] = dot(uClipPlane, world);
    gl_Position = uViewProjection * world;
}
