#version 450
// The id pass: each shape writes its pick id (1-based; 0 is the clear value, nothing).
// Declared so the vertex shader's outputs are consumed (no interface warning).
layout(location = 0) in vec3 vPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 2) flat in vec4 vColour;

layout(location = 0) out uint pickId;

void main() { pickId = uint(vColour.r + 0.5); }
