#version 450
// A scene of your own's meshes: each vertex is the weighted sum of its four joint matrices applied to it (glTF's
// skinning; a mesh with no skin has one matrix, its node's world matrix, at weight 1), then to eye space. Each
// draw of a primitive is one instance of it: its colour, first joint matrix and first pick id are the instance's.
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
// The draw's (engine/render/instances.h: MeshDrawInstance, a vertex binding read once an instance).
layout(location = 6) in vec4 iColour;  // the material's factor times the draw's tint, linear
layout(location = 7) in uvec4 iBases;  // x: the first joint matrix, y: the first pick id (0: not picked)

layout(push_constant) uniform Draw { mat4 view; } draw;

layout(location = 0) out vec3 vPosition;
layout(location = 1) out vec3 vNormal;
layout(location = 2) out vec2 vUv;
layout(location = 3) flat out uint vPickId;
layout(location = 4) flat out vec4 vColour;

void main() {
  uint base = iBases.x;
  mat4 skin = aWeights.x * joints[base + aJoints.x] + aWeights.y * joints[base + aJoints.y] +
              aWeights.z * joints[base + aJoints.z] + aWeights.w * joints[base + aJoints.w];
  mat4 modelView = draw.view * skin;
  vec4 eye = modelView * vec4(aPosition, 1.0);
  vPosition = eye.xyz;
  vNormal = transpose(inverse(mat3(modelView))) * aNormal;
  vUv = aUv;
  vPickId = iBases.y == 0u ? 0u : iBases.y + aPickJoint;  // flat: the provoking (first) vertex's
  vColour = iColour;
  gl_Position = frame.projection * eye;
}
