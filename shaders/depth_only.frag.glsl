#version 330 core
// An occluder's depth pass: depth is all it writes (no colour attachment).
void main() {}
