#version 330 core
// Base colour (times an optional texture) lit by one directional light plus a sky/ground ambient
// term. Lighting happens in linear space; the result is encoded with gamma 2.2 because the
// framebuffer is plain RGBA8 (the same on OSMesa, EGL and a window).
in vec3 vNormal;
in vec2 vUv;
flat in vec4 vBaseColor;    // linear
flat in int vHasTexture;

uniform sampler2D uTexture; // sRGB texture: sampling returns linear values
uniform vec3 uLightDir;     // world space, unit, pointing towards the light

out vec4 fragColor;

void main() {
    vec4 base = vBaseColor;
#ifndef VFC_NO_TEXTURES  // the variant for scenes without a textured material (Renderer::init)
    if (vHasTexture != 0) base *= texture(uTexture, vUv);
#endif
    // Two-sided: imported and generated meshes do not agree on winding.
    vec3 n = normalize(gl_FrontFacing ? vNormal : -vNormal);
    float diffuse = max(dot(n, uLightDir), 0.0);
    float sky = 0.5 + 0.5 * n.y;
    vec3 ambient = mix(vec3(0.10, 0.09, 0.08), vec3(0.22, 0.24, 0.28), sky);
    vec3 lit = base.rgb * (ambient + 0.85 * diffuse);
    fragColor = vec4(pow(lit, vec3(1.0 / 2.2)), 1.0);
}
