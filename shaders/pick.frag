#version 450
// The id pass: each shape writes its pick id (1-based; 0 is the clear value, nothing).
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

layout(location = 0) out uint pickId;

void main() { pickId = uint(draw.colour.r + 0.5); }
