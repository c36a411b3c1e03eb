#version 330 core
// Seeds the frame's depth buffer from depth an occluder drew in the same view: each pixel starts
// a margin behind that depth instead of at the far plane, so fragments further back fail the
// depth test before they are shaded. The margin keeps the frame's own nearest fragment strictly
// in front of the seed, so with GL_LESS the frame is the one a cleared buffer gives
// (docs/occlusion.md, "Seeding the frame's depth").
uniform sampler2D uDepth;   // the occluder's window depths, the viewport's size
uniform ivec2 uOrigin;      // the viewport's lower-left corner in the framebuffer
uniform float uMargin;

void main() {
    float d = texelFetch(uDepth, ivec2(gl_FragCoord.xy) - uOrigin, 0).r;
    gl_FragDepth = min(d + uMargin, 1.0);
}
