#version 450
// colour * (max(0, n.l1) + max(0, n.l2)): no ambient, no specular. Linear values; the sRGB target encodes.
layout(location = 0) in vec3 vPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 2) flat in vec4 vColour;

layout(set = 0, binding = 0) uniform FrameUniforms {
  mat4 projection;
  vec4 light1;
  vec4 light2;
} frame;

layout(location = 0) out vec4 fragColour;

void main() {
  vec3 normal = normalize(vNormal);
  float diffuse = max(0.0, dot(normal, normalize(frame.light1.xyz - vPosition)));
  diffuse += max(0.0, dot(normal, normalize(frame.light2.xyz - vPosition)));
  fragColour = vec4(vColour.rgb * diffuse, vColour.a);  // a < 1: a translucent ghost
}
