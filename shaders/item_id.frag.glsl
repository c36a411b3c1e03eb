#version 330 core
// Writes the leaf's id (leaf ordinal + 1; 0 is the background) into an R32UI target.
uniform uint uId;

out uint fragId;

void main() { fragId = uId; }
