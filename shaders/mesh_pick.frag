#version 450
// The id pass for meshes: the node's pick id, or on a skinned mesh the id of the joint with the largest weight at
// the triangle's provoking vertex.
layout(location = 0) in vec3 vPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec2 vUv;
layout(location = 3) flat in uint vPickId;
layout(location = 4) flat in vec4 vColour;

layout(location = 0) out uint pickId;

void main() { pickId = vPickId; }
