#version 450
// A scene of your own's meshes: each vertex is the weighted sum of its four joint matrices applied to it (glTF's
// skinning; a mesh with no skin has one matrix, its node's world matrix, at weight 1), then to eye space.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;
layout(location = 3) in uvec4 aJoints;
layout(location = 4) in vec4 aWeights;
layout(location = 5) in uint aPickJoint;

layout(set = 0, binding = 0) uniform FrameUniforms {
  mat4 projection;
  vec4 light1;  // eye space
  vec4 light2;
} frame;

layout(std430, set = 1, binding = 0) readonly buffer Joints { mat4 joints[]; };

layout(push_constant) uniform Draw {
  mat4 view;
  vec4 colour;   // the material's factor times the draw's tint, linear
  uvec4 bases;   // x: the first joint matrix, y: the first pick id (0: not picked)
} draw;

layout(location = 0) out vec3 vPosition;
layout(location = 1) out vec3 vNormal;
layout(location = 2) out vec2 vUv;
layout(location = 3) flat out uint vPickId;

void main() {
  uint base = draw.bases.x;
  mat4 skin = aWeights.x * joints[base + aJoints.x] + aWeights.y * joints[base + aJoints.y] +
              aWeights.z * joints[base + aJoints.z] + aWeights.w * joints[base + aJoints.w];
  mat4 modelView = draw.view * skin;
  vec4 eye = modelView * vec4(aPosition, 1.0);
  vPosition = eye.xyz;
  vNormal = transpose(inverse(mat3(modelView))) * aNormal;
  vUv = aUv;
  vPickId = draw.bases.y == 0u ? 0u : draw.bases.y + aPickJoint;  // flat: the provoking (first) vertex's
  gl_Position = frame.projection * eye;
}
