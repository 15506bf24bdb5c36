#version 450
// Solid shading ('f') of a scene of your own's meshes: the base colour, unlit.
layout(location = 0) in vec3 vPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec2 vUv;
layout(location = 3) flat in uint vPickId;

layout(set = 2, binding = 0) uniform sampler2D baseColour;

layout(push_constant) uniform Draw {
  mat4 view;
  vec4 colour;
  uvec4 bases;
} draw;

layout(location = 0) out vec4 fragColour;

void main() { fragColour = vec4((draw.colour * texture(baseColour, vUv)).rgb, draw.colour.a); }
