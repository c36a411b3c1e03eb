#version 330 core
// An occluder's depth pass that also records, per pixel, which draw item's fragment won the depth
// test: its index + 1 into an R32UI target (0: nothing drawn there). The leaves owning a pixel of
// the depth are never judged by that depth (docs/occlusion.md, "Why it is exact").
flat in uint vDrawItem;

out uint fragId;

void main() { fragId = vDrawItem + 1u; }
