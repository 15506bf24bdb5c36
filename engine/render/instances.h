#pragma once
// What each instance of an instanced draw carries (engine/render/renderer.cpp), read by the vertex shaders as
// per-instance vertex attributes (VK_VERTEX_INPUT_RATE_INSTANCE, binding 1; engine/render/pipeline_builder.cpp).
#include <glm/glm.hpp>

namespace kf {

// A robot shape, the arcball or a trail (shaders/mesh.vert, locations 2-9).
struct ShapeInstance {
  glm::mat4 model_view;         // locations 2-5, a column each
  glm::vec4 normal_columns[3];  // 6-8: the inverse transpose of model_view's 3 x 3
  glm::vec4 colour;             // 9: rgb and alpha; the pick pass's r is the pick id
};
static_assert(sizeof(ShapeInstance) == 128);

// A draw of a scene of your own's primitive (shaders/skinned.vert, locations 6-7).
struct MeshDrawInstance {
  glm::vec4 colour;  // 6: the material's factor times the draw's tint, linear
  glm::uvec4 bases;  // 7: x the first joint matrix, y the first pick id (0: not picked)
};
static_assert(sizeof(MeshDrawInstance) == 32);

}  // namespace kf
