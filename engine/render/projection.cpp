#include <glm/gtc/matrix_transform.hpp>

#include "engine/math/arcball.h"
#include "engine/render/frame_renderer.h"

namespace kf {

Projection projection_for(int width, int height) {
  return {frustum_fovy_degrees(width, height), static_cast<double>(width) / height, kNearPlane, kFarPlane};
}

glm::dmat4 projection_matrix(int width, int height) {
  const Projection pr = projection_for(width, height);
  glm::dmat4 p = glm::perspectiveRH_ZO(glm::radians(pr.fovy_degrees), pr.aspect, pr.near_plane, pr.far_plane);
  p[1][1] *= -1.0;  // Vulkan's framebuffer y points down
  return p;
}

}  // namespace kf
