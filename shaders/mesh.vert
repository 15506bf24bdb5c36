#version 450
// Shared by every pipeline: positions and normals to eye space, as the course's basic-gl3 shaders.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

layout(set = 0, binding = 0) uniform FrameUniforms {
  mat4 projection;
  vec4 light1;  // eye space
  vec4 light2;
} frame;

layout(push_constant) uniform Draw {
  mat4 modelView;
  vec4 normalRow0;  // inverse transpose of modelView's 3x3, as three columns
  vec4 normalRow1;
  vec4 normalRow2;
  vec4 colour;      // rgb; for the pick pass, r holds the shape id
} draw;

layout(location = 0) out vec3 vPosition;
layout(location = 1) out vec3 vNormal;

void main() {
  vec4 eye = draw.modelView * vec4(aPosition, 1.0);
  mat3 normalMatrix = mat3(draw.normalRow0.xyz, draw.normalRow1.xyz, draw.normalRow2.xyz);
  vPosition = eye.xyz;
  vNormal = normalMatrix * aNormal;
  gl_Position = frame.projection * eye;
}
