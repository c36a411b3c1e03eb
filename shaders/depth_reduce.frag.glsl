#version 330 core
// One step of the max-depth pyramid: each texel is the maximum of the (up to) 2x2 texels of the
// finer level it covers; an odd last row or column is its own partner (docs/occlusion.md).
uniform sampler2D uSource;  // the depth texture, or the previous R32F level
uniform ivec2 uSourceSize;

out float maxDepth;

void main() {
    ivec2 s0 = 2 * ivec2(gl_FragCoord.xy);
    ivec2 s1 = min(s0 + 1, uSourceSize - 1);
    float a = texelFetch(uSource, s0, 0).r;
    float b = texelFetch(uSource, ivec2(s1.x, s0.y), 0).r;
    float c = texelFetch(uSource, ivec2(s0.x, s1.y), 0).r;
    float d = texelFetch(uSource, s1, 0).r;
    maxDepth = max(max(a, b), max(c, d));
}
