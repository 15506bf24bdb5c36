#version 450
// The plain colour: solid shading, the arcball's wireframe under 'f', motion trails.
// Declared so the vertex shader's outputs are consumed (no interface warning).
layout(location = 0) in vec3 vPosition;
layout(location = 1) in vec3 vNormal;

layout(push_constant) uniform Draw {
  mat4 modelView;
  vec4 normalRow0;
  vec4 normalRow1;
  vec4 normalRow2;
  vec4 colour;
} draw;

layout(location = 0) out vec4 fragColour;

void main() { fragColour = draw.colour; }  // a < 1: a translucent ghost
