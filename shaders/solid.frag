#version 450
// The plain colour: solid shading, the arcball's wireframe under 'f', motion trails.
// Declared so the vertex shader's outputs are consumed (no interface warning).
layout(location = 0) in vec3 vPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 2) flat in vec4 vColour;

layout(location = 0) out vec4 fragColour;

void main() { fragColour = vColour; }  // a < 1: a translucent ghost
