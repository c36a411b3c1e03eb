#version 330 core
// A bounding box for an occlusion query: the unit cube [0, 1]^3 (36 vertices, no buffer: from
// gl_VertexID) scaled onto the box, then moved towards the viewer by uDepthMargin in window depth,
// so a query passes unless the box lies that far behind what is in the depth buffer
// (docs/occlusion.md, "chc++").
uniform mat4 uViewProjection;
uniform vec3 uBoxMin;
uniform vec3 uBoxSize;
uniform float uDepthMargin;

// Every triangle winds clockwise seen from outside the box: BoxQueries culls the faces turned away.
const int kCorners[36] = int[36](0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5, 0, 4, 5, 0, 5, 1,
                                 2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3);

void main() {
    int c = kCorners[gl_VertexID];
    vec3 corner = vec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
    vec4 clip = uViewProjection * vec4(uBoxMin + corner * uBoxSize, 1.0);
    // Window depth is z / w / 2 + 1 / 2: subtracting 2 m w from z moves it by m.
    clip.z -= 2.0 * uDepthMargin * clip.w;
    gl_Position = clip;
}
