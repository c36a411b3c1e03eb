#version 330 core
// An occluder's depth pass and its occlusion queries: depth is all it writes (where the target has
// an item-id attachment, colour writes are masked off).
void main() {}
