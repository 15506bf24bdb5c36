#version 450
// Solid shading ('f') of a scene of your own's meshes: the base colour, unlit.
layout(location = 0) in vec3 vPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec2 vUv;
layout(location = 3) flat in uint vPickId;
layout(location = 4) flat in vec4 vColour;

layout(set = 2, binding = 0) uniform sampler2D baseColour;

layout(location = 0) out vec4 fragColour;

void main() { fragColour = vec4((vColour * texture(baseColour, vUv)).rgb, vColour.a); }
