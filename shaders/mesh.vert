#version 450
// Shared by every robot pipeline: positions and normals to eye space, as the course's basic-gl3 shaders. Each
// shape is one instance of a draw of its kind, with its own matrices and colour.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

layout(set = 0, binding = 0) uniform FrameUniforms {
  mat4 projection;
  vec4 light1;  // eye space
  vec4 light2;
} frame;

// The instance's (engine/render/instances.h: ShapeInstance, a vertex binding read once an instance).
layout(location = 2) in mat4 iModelView;  // locations 2-5
layout(location = 6) in vec4 iNormal0;    // inverse transpose of iModelView's 3x3, as three columns
layout(location = 7) in vec4 iNormal1;
layout(location = 8) in vec4 iNormal2;
layout(location = 9) in vec4 iColour;     // rgb and alpha; for the pick pass, r holds the shape id

layout(location = 0) out vec3 vPosition;
layout(location = 1) out vec3 vNormal;
layout(location = 2) flat out vec4 vColour;

void main() {
  vec4 eye = iModelView * vec4(aPosition, 1.0);
  mat3 normalMatrix = mat3(iNormal0.xyz, iNormal1.xyz, iNormal2.xyz);
  vPosition = eye.xyz;
  vNormal = normalMatrix * aNormal;
  vColour = iColour;
  gl_Position = frame.projection * eye;
}
