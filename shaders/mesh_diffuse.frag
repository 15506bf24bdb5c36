#version 450
// The course's diffuse shading (diffuse.frag) with the base colour of glTF: the factor times the texture, which
// an sRGB image view decodes to linear as it is sampled.
layout(location = 0) in vec3 vPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec2 vUv;
layout(location = 3) flat in uint vPickId;
layout(location = 4) flat in vec4 vColour;

layout(set = 0, binding = 0) uniform FrameUniforms {
  mat4 projection;
  vec4 light1;
  vec4 light2;
} frame;
layout(set = 2, binding = 0) uniform sampler2D baseColour;

layout(location = 0) out vec4 fragColour;

void main() {
  vec4 base = vColour * texture(baseColour, vUv);
  vec3 normal = normalize(vNormal);
  float diffuse = max(0.0, dot(normal, normalize(frame.light1.xyz - vPosition)));
  diffuse += max(0.0, dot(normal, normalize(frame.light2.xyz - vPosition)));
  fragColour = vec4(base.rgb * diffuse, vColour.a);  // a < 1: a translucent ghost
}
